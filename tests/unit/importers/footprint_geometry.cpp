#include "importers/footprint_geometry.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "importers/building_parts.hpp"

namespace polis {
namespace {

Ring rectangle(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

TEST(FootprintGeometry, SignedAreaSign) {
  Ring ring = rectangle(0, 0, 4, 2);
  EXPECT_DOUBLE_EQ(signedArea(ring), 8.0);
  std::reverse(ring.begin(), ring.end());
  EXPECT_DOUBLE_EQ(signedArea(ring), -8.0);
}

TEST(FootprintGeometry, InteriorPointOfUShape) {
  // A U open to the north: its centroid (2, ~1.9) lies in the notch.
  Polygon u{{{0, 0}, {6, 0}, {6, 6}, {4, 6}, {4, 2}, {2, 2}, {2, 6}, {0, 6}}, {}};
  const auto p = interiorPoint(u);
  ASSERT_TRUE(p.has_value());
  EXPECT_TRUE(pointInPolygon(u, *p, 0.0));
  EXPECT_GT(distanceToRing(u.outer, *p), 0.5);
}

TEST(FootprintGeometry, InteriorPointAvoidsCourtyard) {
  Polygon courtyard{rectangle(0, 0, 10, 10), {rectangle(2, 2, 8, 8)}};
  std::reverse(courtyard.holes[0].begin(), courtyard.holes[0].end());
  const auto p = interiorPoint(courtyard);
  ASSERT_TRUE(p.has_value());
  EXPECT_TRUE(pointInPolygon(courtyard, *p, 0.0));
  EXPECT_FALSE(pointInRing(courtyard.holes[0], *p));
  EXPECT_FALSE(interiorPoint(Polygon{{{0, 0}, {1, 0}, {2, 0}}, {}}).has_value());
}

TEST(FootprintGeometry, PointInPolygonTolerance) {
  const Polygon square{rectangle(0, 0, 10, 10), {}};
  EXPECT_TRUE(pointInPolygon(square, {5, 5}, 0.0));
  EXPECT_FALSE(pointInPolygon(square, {10.03, 5}, 0.0));
  EXPECT_TRUE(pointInPolygon(square, {10.03, 5}, 0.05));
  EXPECT_FALSE(pointInPolygon(square, {10.2, 5}, 0.05));
}

BuildingRecord record(int64_t id, bool is_part, Ring outer) {
  BuildingRecord r;
  r.osm_id = id;
  r.is_part = is_part;
  r.polygons.push_back({std::move(outer), {}});
  return r;
}

TEST(BuildingParts, RemovesOnlyOutlinesHoldingParts) {
  std::vector<BuildingRecord> buildings;
  buildings.push_back(record(1, false, rectangle(0, 0, 20, 10)));   // outline with parts
  buildings.push_back(record(2, true, rectangle(0, 0, 10, 10)));    // part
  buildings.push_back(record(3, true, rectangle(10, 0, 20, 10)));   // part
  buildings.push_back(record(4, false, rectangle(20, 0, 30, 10)));  // neighbour sharing a wall
  buildings.push_back(record(5, false, rectangle(500, 500, 510, 510)));
  EXPECT_EQ(removeOutlinesReplacedByParts(buildings), 1u);
  ASSERT_EQ(buildings.size(), 4u);
  EXPECT_EQ(buildings[0].osm_id, 2);
  EXPECT_EQ(buildings[1].osm_id, 3);
  EXPECT_EQ(buildings[2].osm_id, 4);
  EXPECT_EQ(buildings[3].osm_id, 5);
}

TEST(BuildingParts, PartInCourtyardDoesNotReplaceOutline) {
  std::vector<BuildingRecord> buildings;
  BuildingRecord ring_building = record(1, false, rectangle(0, 0, 30, 30));
  Ring hole = rectangle(10, 10, 20, 20);
  std::reverse(hole.begin(), hole.end());
  ring_building.polygons[0].holes.push_back(hole);
  buildings.push_back(ring_building);
  buildings.push_back(record(2, true, rectangle(12, 12, 18, 18)));  // kiosk in the courtyard
  EXPECT_EQ(removeOutlinesReplacedByParts(buildings), 0u);
  EXPECT_EQ(buildings.size(), 2u);
}

TEST(BuildingParts, ManyBuildingsOnGrid) {
  // 100 x 100 outlines, every other one split into two parts.
  std::vector<BuildingRecord> buildings;
  int64_t id = 0;
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 100; ++x) {
      const double x0 = x * 15.0, y0 = y * 15.0;
      buildings.push_back(record(++id, false, rectangle(x0, y0, x0 + 10, y0 + 10)));
      if ((x + y) % 2 == 0) {
        buildings.push_back(record(++id, true, rectangle(x0, y0, x0 + 5, y0 + 10)));
        buildings.push_back(record(++id, true, rectangle(x0 + 5, y0, x0 + 10, y0 + 10)));
      }
    }
  }
  EXPECT_EQ(removeOutlinesReplacedByParts(buildings), 5000u);
  EXPECT_EQ(buildings.size(), 15000u);
}

}  // namespace
}  // namespace polis
