#include "city/roof_inference.hpp"

#include <gtest/gtest.h>

namespace polis {
namespace {

BuildingRecord box(double w, double d, const std::string& type) {
  BuildingRecord r;
  r.building_type = type;
  r.polygons.push_back({{{0, 0}, {w, 0}, {w, d}, {0, d}}, {}});
  return r;
}

TEST(RoofInference, SmallHousesGetPitchedRoofsAndTagsWin) {
  std::vector<BuildingRecord> records{box(8, 14, "house"), box(15, 15, "house"), box(8, 14, "house"),
                                      box(30, 20, "apartments")};
  records[2].roof_shape = "flat";  // tagged: kept
  const auto stats = inferMissingRoofShapes(records);
  EXPECT_EQ(records[0].roof_shape, "gabled");
  EXPECT_EQ(records[1].roof_shape, "hipped") << "square footprints get no ridge";
  EXPECT_EQ(records[2].roof_shape, "flat");
  EXPECT_EQ(records[3].roof_shape, "hipped") << "large pitched roofs are hipped";
  EXPECT_EQ(stats.gabled, 1u);
  EXPECT_EQ(stats.hipped, 2u);
}

TEST(RoofInference, CommercialTallTinyHugePartsAndCourtyardsStayFlat) {
  std::vector<BuildingRecord> records{box(20, 30, "retail"), box(10, 20, "apartments"), box(4, 5, "yes"),
                                      box(60, 40, "yes"), box(8, 14, "house"), box(40, 40, "apartments")};
  records[1].levels = 9;
  records[4].is_part = true;
  records[5].polygons[0].holes.push_back({{10, 10}, {10, 30}, {30, 30}, {30, 10}});
  const auto stats = inferMissingRoofShapes(records);
  for (const auto& r : records) EXPECT_TRUE(r.roof_shape.empty()) << r.building_type;
  EXPECT_EQ(stats.kept_flat, 5u);  // the part is not counted: parts are never inferred
}

}  // namespace
}  // namespace polis

namespace polis {
namespace {

BuildingRecord boxAt(double x0, double w, double d) {
  BuildingRecord r;
  r.building_type = "house";
  r.polygons.push_back({{{x0, 0}, {x0 + w, 0}, {x0 + w, d}, {x0, d}}, {}});
  return r;
}

TEST(RoofInference, TerracedHousesTurnTheirRidgeAlongTheStreet) {
  // Three 6 m wide, 12 m deep houses in a row sharing their long side walls, and one detached.
  std::vector<BuildingRecord> records{boxAt(0, 6, 12), boxAt(6, 6, 12), boxAt(12, 6, 12),
                                      boxAt(40, 6, 12)};
  const auto stats = inferMissingRoofShapes(records);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(records[i].roof_shape, "gabled");
    EXPECT_EQ(records[i].roof_orientation, RoofOrientation::Across) << i;
  }
  EXPECT_EQ(records[3].roof_orientation, RoofOrientation::Unspecified);
  EXPECT_EQ(stats.terraced, 3u);
}

}  // namespace
}  // namespace polis
