// DEM reading, void filling, mosaicking and sampling on small DEMs written at test time.
#include "importers/dem_reader.hpp"

#include <gtest/gtest.h>

#include <GeographicLib/UTMUPS.hpp>
#include <cmath>
#include <random>

#include "dem_test_files.hpp"
#include "importers/dem_void_fill.hpp"

namespace polis {
namespace {

namespace fs = std::filesystem;

const GeoPoint kOrigin{43.7384, 7.4246, 0.0};

// A plane in lon/lat: bilinear interpolation must reproduce it exactly.
double lonLatPlane(double lat, double lon) {
  return 1200.0 * (lon - kOrigin.lon_deg) - 800.0 * (lat - kOrigin.lat_deg) + 40.0;
}

class DemFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::scratchDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir); }

  fs::path writeTiff(const std::string& name, const DemGrid& grid) {
    const fs::path file = dir / name;
    Diagnostics written;
    EXPECT_TRUE(writeDem(file, grid, written)) << file;
    return file;
  }

  fs::path dir;
};

// Expected relative height at local (x, y) for a DEM holding `f` in lon/lat.
double expectedHeight(const DemMosaic& dem, double x, double y,
                      const std::function<double(double, double)>& f) {
  const GeoPoint geo = dem.frame().toGeo({x, y, 0.0});
  return f(geo.lat_deg, geo.lon_deg) - f(kOrigin.lat_deg, kOrigin.lon_deg);
}

TEST(DemVoidFill, ReproducesPlaneInsideAndFillsEdges) {
  const int w = 9, h = 7;
  std::vector<float> values(w * h);
  std::vector<uint8_t> voids(w * h, 0);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) values[r * w + c] = 3.0f * c - 2.0f * r + 10.0f;
  const std::vector<float> truth = values;
  for (int r = 2; r <= 4; ++r)
    for (int c = 3; c <= 6; ++c) voids[r * w + c] = 1;  // interior block
  voids[0] = 1;                                         // corner: one side only
  voids[w * h - 1] = 1;
  EXPECT_EQ(fillVoids(values, w, h, voids), 14u);
  for (int r = 2; r <= 4; ++r)
    for (int c = 3; c <= 6; ++c) EXPECT_NEAR(values[r * w + c], truth[r * w + c], 1e-4);
  // Corner cells have complete pairs neither way: inverse-distance from their two neighbours.
  EXPECT_NEAR(values[0], 0.5 * (truth[1] + truth[w]), 1e-4);
  for (uint8_t v : voids) EXPECT_EQ(v, 0);
}

TEST(DemVoidFill, RowsWithoutNeighboursFillInLaterPasses) {
  const int w = 4, h = 4;
  std::vector<float> values(w * h, 0.0f);
  std::vector<uint8_t> voids(w * h, 1);
  values[0] = 7.0f;  // a single valid cell: its row and column first, the rest next pass
  voids[0] = 0;
  EXPECT_EQ(fillVoids(values, w, h, voids), 15u);
  for (float v : values) EXPECT_FLOAT_EQ(v, 7.0f);

  std::vector<uint8_t> all(w * h, 1);
  EXPECT_EQ(fillVoids(values, w, h, all), 0u);  // nothing to interpolate from
}

TEST_F(DemFiles, GeoTiffBilinearIsExactOnAPlane) {
  const auto file =
      writeTiff("plane.tif", test::lonLatGrid(7.40, 43.76, 0.001, 50, 45, lonLatPlane));
  Diagnostics diagnostics;
  DemMosaic dem(kOrigin);
  ASSERT_TRUE(dem.add(file, diagnostics));
  EXPECT_EQ(diagnostics.count(), 0u);
  EXPECT_NEAR(dem.originElevation(), lonLatPlane(kOrigin.lat_deg, kOrigin.lon_deg), 1e-3);
  EXPECT_NEAR(dem.heightAt(0, 0), 0.0, 1e-3);
  // 0.001° of longitude at 43.74° N is about 80.4 m.
  EXPECT_NEAR(dem.cellSizeM(), 80.4, 0.5);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> offset(-1500.0, 1500.0);
  for (int k = 0; k < 200; ++k) {
    const double x = offset(rng), y = offset(rng);
    ASSERT_TRUE(dem.covers(x, y));
    EXPECT_NEAR(dem.heightAt(x, y), expectedHeight(dem, x, y, lonLatPlane), 2e-3) << x << "," << y;
  }
}

TEST_F(DemFiles, AsciiGridNodataIsFilled) {
  DemGrid grid = test::lonLatGrid(7.41, 43.75, 0.0008, 40, 30, lonLatPlane);
  for (int c = 10; c < 14; ++c) grid.values[12 * grid.width + c] = -9999.0f;
  grid.values[20 * grid.width + 25] = -9999.0f;
  const fs::path file = dir / "plane.asc";
  test::writeAsc(file, grid, -9999.0);
  Diagnostics diagnostics;
  DemMosaic dem(kOrigin);
  ASSERT_TRUE(dem.add(file, diagnostics));
  EXPECT_EQ(diagnostics.count("dem-no-crs"), 1u);  // no .prj: assumed lon/lat
  EXPECT_EQ(diagnostics.count("dem-voids"), 1u);
  // The filled cells lie on the plane again: sample exactly at their centres.
  for (auto [row, col] : {std::pair{12, 10}, {12, 13}, {20, 25}}) {
    const double lat = 43.75 - (row + 0.5) * 0.0008, lon = 7.41 + (col + 0.5) * 0.0008;
    const auto elevation = dem.elevationAt(lat, lon);
    ASSERT_TRUE(elevation);
    EXPECT_NEAR(*elevation, lonLatPlane(lat, lon), 1e-3);
  }
}

TEST_F(DemFiles, SyntheticHgtUsesCellCentresOnDegreeLines) {
  // Integer plane: 1 m per column eastward, 2 m per row southward; one void in the middle.
  const fs::path file = dir / "N43E007.hgt";
  test::writeHgt(file, 1201, [](int row, int col) {
    return static_cast<int16_t>(row == 600 && col == 601 ? -32768 : col + 2 * row);
  });
  Diagnostics diagnostics;
  DemMosaic dem(kOrigin);
  ASSERT_TRUE(dem.add(file, diagnostics));
  EXPECT_EQ(diagnostics.count("dem-voids"), 1u);
  // Cell (0, 0) is centred on 44° N 7° E exactly; 1/1200° per cell.
  EXPECT_NEAR(*dem.elevationAt(44.0, 7.0), 0.0, 1e-4);
  EXPECT_NEAR(*dem.elevationAt(43.0, 8.0), 1200.0 + 2400.0, 1e-3);
  EXPECT_NEAR(*dem.elevationAt(43.5, 7.5), 600.0 + 1200.0, 1e-3);
  EXPECT_NEAR(*dem.elevationAt(43.5, 7.5 + 1.0 / 1200), 601.0 + 1200.0, 1e-3);  // the void
  EXPECT_NEAR(*dem.elevationAt(43.5 - 0.25 / 1200, 7.5 + 0.5 / 1200), 600.5 + 1200.5, 1e-3);
  // Half a cell beyond the degree lines is still this tile; beyond that, nothing.
  EXPECT_TRUE(dem.elevationAt(44.0 + 0.4 / 1200, 7.0));
  EXPECT_FALSE(dem.elevationAt(44.0 + 0.6 / 1200, 7.0));
}

TEST_F(DemFiles, AbuttingTilesJoinWithoutSeam) {
  // West and east halves of one plane, 0.02° each; the border is at 7.42° E.
  const auto west =
      writeTiff("west.tif", test::lonLatGrid(7.40, 43.76, 0.001, 20, 45, lonLatPlane));
  const auto east =
      writeTiff("east.tif", test::lonLatGrid(7.42, 43.76, 0.001, 20, 45, lonLatPlane));
  Diagnostics diagnostics;
  const DemMosaic dem = loadDemMosaic({west, east}, kOrigin, diagnostics);
  ASSERT_EQ(dem.rasterCount(), 2u);
  const double border_x = dem.frame().toLocal2d(kOrigin.lat_deg, 7.42).x;
  for (double dx = -120; dx <= 120; dx += 7.5) {
    for (double y : {-900.0, -13.0, 0.0, 640.0}) {
      const double x = border_x + dx;
      EXPECT_NEAR(dem.heightAt(x, y), expectedHeight(dem, x, y, lonLatPlane), 2e-3) << dx;
    }
  }
}

TEST_F(DemFiles, SrtmTilesSharingAnEdgeJoinWithoutSeam) {
  // N43E007 and N43E008 share the column on 8° E, as real SRTM neighbours do.
  test::writeHgt(dir / "N43E007.hgt", 1201,
                 [](int row, int col) { return static_cast<int16_t>(col + 2 * row); });
  test::writeHgt(dir / "N43E008.hgt", 1201,
                 [](int row, int col) { return static_cast<int16_t>(col + 1200 + 2 * row); });
  Diagnostics diagnostics;
  const DemMosaic dem =
      loadDemMosaic({dir / "N43E007.hgt", dir / "N43E008.hgt"}, kOrigin, diagnostics);
  ASSERT_EQ(dem.rasterCount(), 2u);
  auto truth = [](double lat, double lon) { return (lon - 7.0) * 1200 + (44.0 - lat) * 2400; };
  for (double cells = -3; cells <= 3; cells += 0.125) {
    const double lon = 8.0 + cells / 1200, lat = 43.6 + cells / 5000;
    EXPECT_NEAR(*dem.elevationAt(lat, lon), truth(lat, lon), 1e-3) << cells;
  }
}

TEST_F(DemFiles, FirstRasterWinsWhereTilesOverlap) {
  const auto low = writeTiff(
      "low.tif", test::lonLatGrid(7.40, 43.76, 0.001, 40, 45, [](double, double) { return 10.0; }));
  const auto high = writeTiff("high.tif", test::lonLatGrid(7.41, 43.76, 0.001, 40, 45,
                                                           [](double, double) { return 50.0; }));
  Diagnostics diagnostics;
  const DemMosaic dem = loadDemMosaic({low, high}, kOrigin, diagnostics);
  EXPECT_NEAR(*dem.elevationAt(43.74, 7.425), 10.0, 1e-4);  // both cover: the first
  EXPECT_NEAR(*dem.elevationAt(43.74, 7.445), 50.0, 1e-4);  // only the second
}

TEST_F(DemFiles, ProjectedGeoTiffIsSampledInItsOwnCrs) {
  // UTM zone 32 N, 25 m cells, a plane in easting/northing.
  int zone = 0;
  bool north = true;
  double e0 = 0, n0 = 0;
  GeographicLib::UTMUPS::Forward(kOrigin.lat_deg, kOrigin.lon_deg, zone, north, e0, n0);
  ASSERT_EQ(zone, 32);
  auto plane = [&](double e, double n) { return 0.03 * (e - e0) + 0.05 * (n - n0) + 100.0; };
  DemGrid grid;
  grid.width = 160;
  grid.height = 160;
  grid.epsg = 32632;
  const double west = std::floor(e0 / 25) * 25 - 2000, top = std::floor(n0 / 25) * 25 + 2000;
  grid.geotransform = {west, 25, 0, top, 0, -25};
  for (int row = 0; row < grid.height; ++row)
    for (int col = 0; col < grid.width; ++col)
      grid.values.push_back(
          static_cast<float>(plane(west + (col + 0.5) * 25, top - (row + 0.5) * 25)));
  const auto file = writeTiff("utm.tif", grid);
  Diagnostics diagnostics;
  DemMosaic dem(kOrigin);
  ASSERT_TRUE(dem.add(file, diagnostics));
  EXPECT_EQ(diagnostics.count(), 0u);
  EXPECT_NEAR(dem.cellSizeM(), 25.0, 0.1);
  for (double x : {-1500.0, -300.0, 0.0, 420.0, 1700.0}) {
    for (double y : {-1600.0, 10.0, 1200.0}) {
      const GeoPoint geo = dem.frame().toGeo({x, y, 0.0});
      double e = 0, n = 0;
      GeographicLib::UTMUPS::Forward(geo.lat_deg, geo.lon_deg, zone, north, e, n, 32);
      EXPECT_NEAR(dem.heightAt(x, y), plane(e, n) - plane(e0, n0), 1e-3);
    }
  }
}

TEST_F(DemFiles, AreaWindowMatchesWholeRaster) {
  auto bumpy = [](double lat, double lon) {
    return 100.0 * std::sin(lat * 300.0) + 60.0 * std::cos(lon * 250.0);
  };
  const auto file = writeTiff("bumpy.tif", test::lonLatGrid(7.30, 43.85, 0.001, 250, 220, bumpy));
  Diagnostics diagnostics;
  DemMosaic whole(kOrigin), window(kOrigin);
  ASSERT_TRUE(whole.add(file, diagnostics));
  DemLoadOptions options;
  options.area = LocalBounds{{-800, -600}, {900, 700}};
  options.margin_m = 200;
  ASSERT_TRUE(window.add(file, diagnostics, options));
  EXPECT_FALSE(window.covers(-5000, 0));  // only the window was read
  EXPECT_NEAR(window.originElevation(), whole.originElevation(), 1e-6);
  for (double x = -1000; x <= 1100; x += 97)
    for (double y = -800; y <= 900; y += 101)
      EXPECT_NEAR(window.heightAt(x, y), whole.heightAt(x, y), 1e-6);

  // A raster entirely outside the area is skipped without a warning.
  options.area = LocalBounds{{40000, 40000}, {41000, 41000}};
  DemMosaic outside(kOrigin);
  EXPECT_FALSE(outside.add(file, diagnostics, options));
  EXPECT_EQ(diagnostics.count(), 0u);
}

TEST_F(DemFiles, BeyondTheRasterEdgeHeightsContinueLevel) {
  const auto file =
      writeTiff("small.tif", test::lonLatGrid(7.42, 43.74, 0.001, 10, 10, lonLatPlane));
  Diagnostics diagnostics;
  DemMosaic dem(kOrigin);
  ASSERT_TRUE(dem.add(file, diagnostics));
  // North-east corner cell centre, and far beyond it to the north-east.
  const double corner_lat = 43.74 - 0.0005, corner_lon = 7.42 + 0.0095;
  const glm::dvec2 corner = dem.frame().toLocal2d(corner_lat, corner_lon);
  EXPECT_FALSE(dem.covers(corner.x + 3000, corner.y + 3000));
  const double far = dem.heightAt(corner.x + 3000, corner.y + 3000);
  EXPECT_NEAR(far, lonLatPlane(43.7395, 7.4295) - dem.originElevation(), 1e-3);
}

TEST_F(DemFiles, BadFilesAreSkippedWithAWarning) {
  const fs::path garbage = dir / "garbage.tif", short_hgt = dir / "N43E007.hgt";
  const fs::path bad_asc = dir / "broken.asc", misnamed = dir / "monaco.hgt";
  std::ofstream(garbage) << "this is not a TIFF";
  test::writeHgt(dir / "full.hgt", 1201, [](int, int) { return int16_t{5}; });
  fs::copy_file(dir / "full.hgt", misnamed);
  fs::resize_file(dir / "full.hgt", 100000);
  fs::rename(dir / "full.hgt", short_hgt);
  std::ofstream(bad_asc) << "ncols x\nnrows 3\nxllcorner 7\n1 2 3\n";
  const fs::path missing = dir / "missing.tif";
  // A GeoTIFF cut in half: depending on where its directory lies, unreadable or corrupt.
  const fs::path truncated =
      writeTiff("truncated.tif", test::lonLatGrid(7.40, 43.76, 0.0002, 300, 300, lonLatPlane));
  fs::resize_file(truncated, fs::file_size(truncated) / 2);

  Diagnostics diagnostics;
  DemLoadOptions options;
  options.area = LocalBounds{{-1000, -1000}, {1000, 1000}};
  const DemMosaic dem = loadDemMosaic({garbage, short_hgt, bad_asc, misnamed, missing, truncated},
                                      kOrigin, diagnostics, options);
  diagnostics.print(stdout);
  EXPECT_TRUE(dem.empty());
  EXPECT_EQ(dem.heightAt(100, 100), 0.0);  // flat ground
  EXPECT_EQ(diagnostics.count(), 7u);
  EXPECT_EQ(diagnostics.count("dem-corrupt") + diagnostics.count("dem-unreadable"), 5u);
  EXPECT_GE(diagnostics.count("dem-corrupt"), 1u);  // short .hgt
  EXPECT_EQ(diagnostics.count("dem-missing"), 1u);
  EXPECT_GE(diagnostics.count("dem-unreadable"), 3u);   // garbage, broken header, bad name
  EXPECT_EQ(diagnostics.count("dem-no-coverage"), 1u);  // then one notice: flat ground
  for (const auto& d : diagnostics.all()) {
    if (d.kind == "dem-no-coverage") continue;
    EXPECT_NE(d.where.find(dir.string()), std::string::npos) << d.where;
    EXPECT_NE(d.message.find("DEM skipped"), std::string::npos) << d.message;
  }
  const auto all = diagnostics.all();
  const auto hgt = std::find_if(all.begin(), all.end(), [](const Diagnostic& d) {
    return d.where.find("N43E007.hgt") != std::string::npos;
  });
  ASSERT_NE(hgt, all.end());
  EXPECT_NE(hgt->message.find("100000 bytes"), std::string::npos) << hgt->message;
}

TEST_F(DemFiles, TilesOutsideTheSceneAreaGiveFlatGround) {
  // A DEM near Aachen for a scene at Monaco.
  const auto file =
      writeTiff("aachen.tif", test::lonLatGrid(6.0, 50.8, 0.001, 30, 30, lonLatPlane));
  Diagnostics diagnostics;
  DemLoadOptions options;
  options.area = LocalBounds{{-1500, -1500}, {1500, 1500}};
  const DemMosaic dem = loadDemMosaic({file}, kOrigin, diagnostics, options);
  EXPECT_TRUE(dem.empty());
  EXPECT_EQ(diagnostics.count(), 1u);
  EXPECT_EQ(diagnostics.count("dem-no-coverage"), 1u);
  EXPECT_EQ(dem.heightAt(0, 0), 0.0);

  Diagnostics none;
  EXPECT_TRUE(loadDemMosaic({}, kOrigin, none, options).empty());
  EXPECT_EQ(none.count(), 0u);  // no DEM configured: flat by choice, nothing to report
}

}  // namespace
}  // namespace polis
