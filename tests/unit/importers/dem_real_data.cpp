// The real SRTM3 tile N43E007 around Monaco (shared data folder: $POLIS_DATA, else
// <source>/../shared/data). Skipped when the data is absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "dem_test_files.hpp"
#include "importers/dem_reader.hpp"

namespace polis {
namespace {

const GeoPoint kMonaco{43.7384, 7.4246, 0.0};

TEST(DemRealData, MonacoHeightsArePlausible) {
  const auto file = test::dataFile("dem/N43E007.hgt");
  if (file.empty()) GTEST_SKIP() << "dem/N43E007.hgt not found (set POLIS_DATA)";
  Diagnostics diagnostics;
  const auto start = std::chrono::steady_clock::now();
  const DemMosaic dem = loadDemMosaic({file}, kMonaco, diagnostics);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  diagnostics.print(stdout);
  std::printf("N43E007.hgt: loaded in %.3f s, cell %.1f m, origin elevation %.1f m\n", seconds,
              dem.cellSizeM(), dem.originElevation());
  ASSERT_EQ(dem.rasterCount(), 1u);
  EXPECT_EQ(diagnostics.count(), diagnostics.count("dem-voids"));  // voids are the only remark
  // 3" of longitude, measured at the tile's centre (43.5° N).
  EXPECT_NEAR(dem.cellSizeM(), 67.3, 0.5);

  // The sea south of Monaco is at about 0 m.
  for (double lat : {43.715, 43.72, 43.725})
    EXPECT_NEAR(*dem.elevationAt(lat, 7.43), 0.0, 3.0) << lat;
  // The origin (Monaco-Ville / La Condamine) lies low, on the slope above the harbour.
  EXPECT_GT(dem.originElevation(), 0.0);
  EXPECT_LT(dem.originElevation(), 120.0);
  EXPECT_NEAR(dem.heightAt(0, 0), 0.0, 1e-9);
  // Within 1 km north the slope climbs steeply: heights of tens to a few hundred metres.
  double highest = -1e9;
  for (double y = 0; y <= 1000; y += 50) highest = std::max(highest, dem.heightAt(0, y));
  std::printf("highest within 1 km north: %.1f m above the origin\n", highest);
  EXPECT_GT(highest, 60.0);
  EXPECT_LT(highest, 450.0);
  // Mont Agel (1148 m summit) near 43.77 N 7.42 E.
  const double agel = *dem.elevationAt(43.77, 7.42);
  std::printf("Mont Agel sample: %.1f m\n", agel);
  EXPECT_GT(agel, 900.0);
  EXPECT_LT(agel, 1200.0);
  // The same place through the local frame: about 3.5 km north and 0.4 km west.
  const glm::dvec2 agel_local = dem.frame().toLocal2d(43.77, 7.42);
  EXPECT_NEAR(agel_local.y, 3510.0, 20.0);
  EXPECT_NEAR(agel_local.x, -370.0, 20.0);
  EXPECT_NEAR(dem.heightAt(agel_local.x, agel_local.y), agel - dem.originElevation(), 0.01);
  // Whole tile: SRTM3 has no elevation below the Dead Sea or above Mont Blanc, voids filled.
  for (double lat = 43.0; lat <= 44.0; lat += 0.05) {
    for (double lon = 7.0; lon <= 8.0; lon += 0.05) {
      const double h = *dem.elevationAt(lat, lon);
      EXPECT_GT(h, -50.0);
      EXPECT_LT(h, 4810.0);
    }
  }
}

}  // namespace
}  // namespace polis
