// Sea polygons from hand-made coastlines in a 100 m x 100 m scene (land on the left).
#include "city/coastline.hpp"

#include <gtest/gtest.h>

#include "city/ground_layers.hpp"

namespace polis {
namespace {

const LocalBounds kScene{{0, 0}, {100, 100}};

CoastlineRecord coast(int64_t id, int64_t first, int64_t last, std::vector<glm::dvec2> points) {
  return {id, first, last, std::move(points)};
}

double ringArea(const Ring& ring) {
  double a = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const glm::dvec2 p = ring[i], q = ring[(i + 1) % ring.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;
}

double seaArea(const SeaResult& sea) {
  double a = 0;
  for (const Polygon& p : sea.polygons) {
    a += ringArea(p.outer);
    for (const Ring& hole : p.holes) a += ringArea(hole);  // clockwise: negative
  }
  return a;
}

bool allPoints(const SeaResult& sea, auto predicate) {
  for (const Polygon& p : sea.polygons)
    for (const glm::dvec2& q : p.outer)
      if (!predicate(q)) return false;
  return !sea.polygons.empty();
}

// Two ways, joined at node 2, running east along y = 50 across the whole scene (and beyond).
std::vector<CoastlineRecord> eastward() {
  return {coast(2, 2, 3, {{40, 50}, {130, 50}}), coast(1, 1, 2, {{-30, 50}, {40, 50}})};
}

TEST(Coastline, SeaOnTheRightOfJoinedWays) {
  Diagnostics diagnostics;
  const SeaResult sea = seaPolygons(eastward(), kScene, diagnostics);
  EXPECT_EQ(diagnostics.count(), 0u);
  EXPECT_EQ(sea.chains, 1u);
  EXPECT_NEAR(seaArea(sea), 5000.0, 1.0);  // the southern half
  EXPECT_TRUE(allPoints(sea, [](glm::dvec2 p) { return p.y <= 50.001; }));
  EXPECT_GT(ringArea(sea.polygons[0].outer), 0.0);  // counter-clockwise
}

TEST(Coastline, ReversedWayPutsTheSeaNorth) {
  Diagnostics diagnostics;
  const SeaResult sea =
      seaPolygons({coast(1, 1, 2, {{130, 50}, {-30, 50}})}, kScene, diagnostics);
  EXPECT_NEAR(seaArea(sea), 5000.0, 1.0);
  EXPECT_TRUE(allPoints(sea, [](glm::dvec2 p) { return p.y >= 49.999; }));
}

TEST(Coastline, BayEnteringAndLeavingThroughOneEdge) {
  // Up from the southern edge, east, and back down: the sea is inside the U.
  Diagnostics diagnostics;
  const SeaResult sea = seaPolygons(
      {coast(1, 1, 2, {{20, -10}, {20, 60}, {80, 60}, {80, -10}})}, kScene, diagnostics);
  EXPECT_NEAR(seaArea(sea), 60.0 * 60.0, 1.0);
}

TEST(Coastline, IslandIsAHoleInTheSea) {
  auto ways = eastward();
  // A 10 m square island in the sea, counter-clockwise (land inside), one closed way.
  ways.push_back(coast(9, 7, 7, {{40, 10}, {50, 10}, {50, 20}, {40, 20}, {40, 10}}));
  Diagnostics diagnostics;
  const SeaResult sea = seaPolygons(ways, kScene, diagnostics);
  EXPECT_EQ(sea.chains, 2u);
  EXPECT_NEAR(seaArea(sea), 5000.0 - 100.0, 1.0);
}

TEST(Coastline, SceneWithoutCrossingIsSeaOrLandBySide) {
  Diagnostics diagnostics;
  // A coastline far to the north, running east: the scene is on its sea side.
  const SeaResult all_sea =
      seaPolygons({coast(1, 1, 2, {{-100, 300}, {200, 300}})}, kScene, diagnostics);
  EXPECT_NEAR(seaArea(all_sea), 10000.0, 1.0);
  const SeaResult land =
      seaPolygons({coast(1, 1, 2, {{200, 300}, {-100, 300}})}, kScene, diagnostics);
  EXPECT_TRUE(land.polygons.empty());
  EXPECT_EQ(diagnostics.count(), 0u);
}

TEST(Coastline, ChainEndingInsideIsExtendedWithAWarning) {
  Diagnostics diagnostics;
  // Cut off by the extract at (60, 50), which is nearest to the eastern edge (40 m).
  const SeaResult sea = seaPolygons({coast(5, 1, 2, {{-30, 50}, {60, 50}})}, kScene, diagnostics);
  ASSERT_EQ(diagnostics.count(), 1u);
  EXPECT_EQ(diagnostics.all()[0].kind, "coastline");
  EXPECT_EQ(diagnostics.all()[0].where, "way 5");
  EXPECT_NEAR(seaArea(sea), 5000.0, 1.0);  // (60,50) -> (100,50): the southern half again
}

TEST(Coastline, SeaIsDrawnInTheWaterLayer) {
  OsmImportResult osm;
  osm.coastlines = eastward();
  GroundLayerOptions options;
  options.sea_extent = kScene;
  Diagnostics diagnostics;
  const GroundMesh mesh = buildGroundLayers(osm, diagnostics, options);
  EXPECT_EQ(diagnostics.count(), 0u);
  EXPECT_EQ(mesh.stats.sea_polygons, 1u);
  ASSERT_EQ(mesh.draws.size(), 1u);
  EXPECT_EQ(mesh.draws[0].layer, GroundLayer::Water);
  EXPECT_EQ(mesh.draws[0].material, GroundMaterial::Water);
  EXPECT_NEAR(mesh.draws[0].area_m2, 5000.0, 1.0);
  // Without an extent there is no sea.
  EXPECT_TRUE(buildGroundLayers(osm, diagnostics, {}).draws.empty());
}

}  // namespace
}  // namespace polis
