// Tag combinations -> heights, shapes and colours (OSM Simple 3D Buildings).
#include "city/building_spec.hpp"

#include <gtest/gtest.h>

namespace polis {
namespace {

BuildingRecord box(double w = 20, double d = 10, std::string type = "yes") {
  BuildingRecord r;
  r.osm_id = 4711;
  r.building_type = std::move(type);
  r.polygons.push_back({{{0, 0}, {w, 0}, {w, d}, {0, d}}, {}});
  return r;
}

BuildingSpec resolve(const BuildingRecord& r, Diagnostics* out = nullptr) {
  Diagnostics local;
  return resolveBuildingSpec(r, "test way 4711", out ? *out : local);
}

TEST(RoofShapeNames, ParsesOsmValuesAndSynonyms) {
  EXPECT_EQ(parseRoofShape("gabled"), RoofShape::Gabled);
  EXPECT_EQ(parseRoofShape("gable"), RoofShape::Gabled);
  EXPECT_EQ(parseRoofShape("hip"), RoofShape::Hipped);
  EXPECT_EQ(parseRoofShape("half-hipped"), RoofShape::HalfHipped);
  EXPECT_EQ(parseRoofShape("half_hipped"), RoofShape::HalfHipped);
  EXPECT_EQ(parseRoofShape("pyramid"), RoofShape::Pyramidal);
  EXPECT_EQ(parseRoofShape("Skillion"), RoofShape::Skillion);
  EXPECT_EQ(parseRoofShape("lean_to"), RoofShape::Skillion);
  EXPECT_EQ(parseRoofShape("onion"), RoofShape::Onion);
  EXPECT_EQ(parseRoofShape("many"), std::nullopt);
  EXPECT_EQ(parseRoofShape("quadruple_saltbox"), std::nullopt);
  for (int s = 0; s < kRoofShapeCount; ++s) {
    const auto shape = static_cast<RoofShape>(s);
    EXPECT_EQ(parseRoofShape(roofShapeName(shape)), shape) << roofShapeName(shape);
  }
}

TEST(BuildingSpecHeights, HeightIsTotalIncludingRoof) {
  BuildingRecord r = box();
  r.height_m = 12;
  BuildingSpec s = resolve(r);
  EXPECT_EQ(s.roof_shape, RoofShape::Flat);
  EXPECT_DOUBLE_EQ(s.wall_top_m, 12);
  EXPECT_DOUBLE_EQ(s.roof_top_m, 12);

  r.roof_shape = "gabled";
  r.roof_height_m = 4;
  s = resolve(r);
  EXPECT_DOUBLE_EQ(s.wall_top_m, 8);
  EXPECT_DOUBLE_EQ(s.roof_top_m, 12);
  EXPECT_FLOAT_EQ(s.levels, 3);  // 8 m of walls
}

TEST(BuildingSpecHeights, LevelsAndRoofLevels) {
  BuildingRecord r = box();
  r.levels = 4;
  BuildingSpec s = resolve(r);
  EXPECT_DOUBLE_EQ(s.wall_top_m, 12);
  EXPECT_FLOAT_EQ(s.levels, 4);

  r.roof_shape = "hipped";
  r.roof_levels = 1;
  s = resolve(r);
  EXPECT_DOUBLE_EQ(s.wall_top_m, 12);
  EXPECT_DOUBLE_EQ(s.roof_top_m, 15);

  r.roof_levels.reset();
  r.roof_height_m = 2.5;
  s = resolve(r);
  EXPECT_DOUBLE_EQ(s.roof_top_m, 14.5);
}

TEST(BuildingSpecHeights, MinHeightAndMinLevelRaiseTheBase) {
  BuildingRecord r = box();
  r.height_m = 10;
  r.min_height_m = 5;
  BuildingSpec s = resolve(r);
  EXPECT_DOUBLE_EQ(s.base_m, 5);
  EXPECT_DOUBLE_EQ(s.wall_top_m, 10);

  BuildingRecord p = box();
  p.levels = 5;
  p.min_level = 2;
  s = resolve(p);
  EXPECT_DOUBLE_EQ(s.base_m, 6);
  EXPECT_DOUBLE_EQ(s.wall_top_m, 15);
  EXPECT_FLOAT_EQ(s.levels, 3);
}

TEST(BuildingSpecHeights, RoofOnlyPart) {
  BuildingRecord r = box(8, 8);
  r.height_m = 30;
  r.min_height_m = 24;
  r.roof_height_m = 6;
  r.roof_shape = "dome";
  const BuildingSpec s = resolve(r);
  EXPECT_DOUBLE_EQ(s.base_m, 24);
  EXPECT_DOUBLE_EQ(s.wall_top_m, 24);
  EXPECT_DOUBLE_EQ(s.roof_top_m, 30);
  EXPECT_FLOAT_EQ(s.levels, 0);
}

TEST(BuildingSpecHeights, DefaultsByType) {
  EXPECT_DOUBLE_EQ(defaultHeightForType("house"), 7);
  EXPECT_DOUBLE_EQ(defaultHeightForType("garage"), 3);
  EXPECT_DOUBLE_EQ(defaultHeightForType("church"), 20);
  EXPECT_DOUBLE_EQ(defaultHeightForType("cathedral"), 30);
  EXPECT_DOUBLE_EQ(defaultHeightForType("apartments"), 12);
  EXPECT_DOUBLE_EQ(defaultHeightForType("retail"), 10);
  EXPECT_DOUBLE_EQ(defaultHeightForType("industrial"), 8);
  EXPECT_DOUBLE_EQ(defaultHeightForType("shed"), 3);
  EXPECT_DOUBLE_EQ(defaultHeightForType("yes"), 9);
  EXPECT_DOUBLE_EQ(defaultHeightForType("no_such_type"), 9);

  const BuildingSpec s = resolve(box(10, 8, "garage"));
  EXPECT_DOUBLE_EQ(s.roof_top_m, 3);
  EXPECT_FLOAT_EQ(s.levels, 1);
}

TEST(BuildingSpecHeights, DefaultRoofHeightFollowsTheFootprint) {
  BuildingRecord r = box(20, 10, "house");
  r.roof_shape = "gabled";
  BuildingSpec s = resolve(r);
  EXPECT_DOUBLE_EQ(s.roof_top_m, 7);  // the type's total height
  const double roof = s.roof_top_m - s.wall_top_m;
  EXPECT_GE(roof, 2);
  EXPECT_LE(roof, 0.6 * 7 + 1e-9);

  BuildingRecord big = box(60, 40);
  big.roof_shape = "hipped";
  big.levels = 4;
  s = resolve(big);
  EXPECT_DOUBLE_EQ(s.roof_top_m - s.wall_top_m, 8);  // 0.5 x 40 m clamped to 8 m

  BuildingRecord low = box(20, 10);
  low.roof_shape = "gabled";
  low.height_m = 4;
  s = resolve(low);
  EXPECT_LE(s.roof_top_m - s.wall_top_m, 0.6 * 4 + 1e-9);  // never most of the building
  EXPECT_DOUBLE_EQ(s.roof_top_m, 4);
}

TEST(BuildingSpecHeights, UnusableValuesWarnAndFallBack) {
  BuildingRecord r = box();
  r.height_m = 10;
  r.min_height_m = 12;
  Diagnostics d;
  BuildingSpec s = resolve(r, &d);
  EXPECT_DOUBLE_EQ(s.base_m, 0);
  EXPECT_EQ(d.count("bad-height"), 1u);

  BuildingRecord tall = box();
  tall.height_m = 5000;
  Diagnostics d2;
  s = resolve(tall, &d2);
  EXPECT_DOUBLE_EQ(s.roof_top_m, 9);  // building=yes default
  EXPECT_EQ(d2.count("bad-height"), 1u);

  BuildingRecord roof = box();
  roof.height_m = 6;
  roof.roof_shape = "gabled";
  roof.roof_height_m = 9;
  Diagnostics d3;
  s = resolve(roof, &d3);
  EXPECT_DOUBLE_EQ(s.roof_top_m, 6);
  EXPECT_GE(s.wall_top_m, s.base_m);
  EXPECT_EQ(d3.count("bad-height"), 1u);
}

TEST(BuildingSpecShape, UnknownShapeIsFlatWithWarning) {
  BuildingRecord r = box();
  r.roof_shape = "many";
  r.height_m = 10;
  Diagnostics d;
  const BuildingSpec s = resolve(r, &d);
  EXPECT_EQ(s.roof_shape, RoofShape::Flat);
  EXPECT_TRUE(s.unknown_roof_shape);
  EXPECT_DOUBLE_EQ(s.roof_top_m, s.wall_top_m);
  ASSERT_EQ(d.count("unknown-roof-shape"), 1u);
  EXPECT_EQ(d.all()[0].where, "test way 4711");
}

TEST(BuildingSpecShape, DirectionAndOrientationPassThrough) {
  BuildingRecord r = box();
  r.roof_shape = "skillion";
  r.roof_direction_deg = 135;
  r.roof_orientation = RoofOrientation::Across;
  const BuildingSpec s = resolve(r);
  EXPECT_EQ(s.roof_shape, RoofShape::Skillion);
  ASSERT_TRUE(s.roof_direction_deg);
  EXPECT_DOUBLE_EQ(*s.roof_direction_deg, 135);
  EXPECT_EQ(s.roof_orientation, RoofOrientation::Across);
}

TEST(BuildingSpecColour, TaggedThenMaterialThenPalette) {
  BuildingRecord r = box();
  r.building_colour = glm::vec3(0.1f, 0.2f, 0.3f);
  r.roof_colour = glm::vec3(0.4f, 0.5f, 0.6f);
  BuildingSpec s = resolve(r);
  EXPECT_EQ(s.wall_colour, glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(s.roof_colour, glm::vec3(0.4f, 0.5f, 0.6f));

  BuildingRecord brick = box();
  brick.building_material = "brick";
  brick.roof_material = "slate";
  s = resolve(brick);
  EXPECT_GT(s.wall_colour.r, 2 * s.wall_colour.g);  // brick red
  EXPECT_LT(s.roof_colour.r, 0.1f);                 // dark slate

  // Untagged: a palette colour chosen by id, the same on every run.
  BuildingRecord a = box(), b = box();
  b.osm_id = a.osm_id;
  EXPECT_EQ(resolve(a).wall_colour, resolve(b).wall_colour);
  bool varies = false;
  for (int64_t id = 1; id < 20; ++id) {
    BuildingRecord c = box();
    c.osm_id = id;
    varies = varies || resolve(c).wall_colour != resolve(a).wall_colour;
    EXPECT_GT(resolve(c).wall_colour.r, 0.3f);  // light plaster, never dark
  }
  EXPECT_TRUE(varies);
}

TEST(BuildingSpecColour, RoofDefaultsByShape) {
  BuildingRecord flat = box();
  const BuildingSpec f = resolve(flat);
  EXPECT_NEAR(f.roof_colour.r, f.roof_colour.g, 0.02f);  // grey
  for (int64_t id = 1; id < 20; ++id) {
    BuildingRecord pitched = box();
    pitched.osm_id = id;
    pitched.roof_shape = "gabled";
    const BuildingSpec p = resolve(pitched);
    // Tiles or slate: darker than plaster, red at least as strong as blue... or slate blue-grey.
    EXPECT_LT(p.roof_colour.r, 0.5f);
  }
}

}  // namespace
}  // namespace polis
