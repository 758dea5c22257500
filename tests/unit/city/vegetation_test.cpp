#include "city/vegetation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace polis {
namespace {

Polygon squareWithHole() {
  Polygon polygon;
  polygon.outer = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  polygon.holes = {{{40, 40}, {40, 60}, {60, 60}, {60, 40}}};
  return polygon;
}

TEST(PoissonDisk, RespectsMinimumDistance) {
  const auto points = poissonDiskInPolygon(squareWithHole(), 6, 42, 100000);
  ASSERT_GT(points.size(), 100u);  // ~10000 m² at one tree per ~50 m²
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j)
      ASSERT_GE(glm::distance(points[i], points[j]), 6.0 - 1e-9);
}

TEST(PoissonDisk, InsidePolygonAndNotInHoles) {
  for (const glm::dvec2& p : poissonDiskInPolygon(squareWithHole(), 6, 7, 100000)) {
    EXPECT_TRUE(p.x >= 0 && p.x <= 100 && p.y >= 0 && p.y <= 100);
    EXPECT_FALSE(p.x > 40 && p.x < 60 && p.y > 40 && p.y < 60) << p.x << "," << p.y;
  }
}

TEST(PoissonDisk, DeterministicPerSeed) {
  const auto a = poissonDiskInPolygon(squareWithHole(), 6, 3, 100000);
  const auto b = poissonDiskInPolygon(squareWithHole(), 6, 3, 100000);
  const auto c = poissonDiskInPolygon(squareWithHole(), 6, 4, 100000);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(PoissonDisk, CapsTheCount) {
  EXPECT_EQ(poissonDiskInPolygon(squareWithHole(), 6, 1, 25).size(), 25u);
}

TEST(TreeRow, EveryEightMetres) {
  const auto points = treeRowPositions({{0, 0}, {20, 0}, {20, 20}}, 8);
  // 40 m of line: trees at 0, 8, 16, 24, 32 and the end (8 m after the last).
  ASSERT_EQ(points.size(), 6u);
  for (std::size_t i = 1; i < points.size(); ++i) {
    // Along the line each step is 8 m; across the corner the straight distance is shorter.
    EXPECT_LE(glm::distance(points[i - 1], points[i]), 8.0 + 1e-9);
    EXPECT_GE(glm::distance(points[i - 1], points[i]), 5.0);
  }
  EXPECT_NEAR(points[2].x, 16, 1e-9);
  EXPECT_NEAR(points[3].y, 4, 1e-9);  // 24 m: 4 m up the second leg
}

TEST(TreeHeight, FromCircumference) {
  // 1.5 m girth: diameter 0.477 m -> about 9.5 m.
  EXPECT_NEAR(treeHeightFromCircumference(1.5), 1.5 / std::numbers::pi * 20, 1e-9);
  EXPECT_EQ(treeHeightFromCircumference(0.05), 4.0);
  EXPECT_EQ(treeHeightFromCircumference(10.0), 25.0);
}

TEST(TreeModel, FromLeafTypeAndGenus) {
  TreeTags pine;
  pine.genus = "Picea";
  EXPECT_EQ(treeModelFor(pine, 15, false), TreeModel::Pine);
  TreeTags needle;
  needle.leaf_type = LeafType::Needleleaved;
  EXPECT_EQ(treeModelFor(needle, 5, false), TreeModel::PineSmall);
  EXPECT_EQ(treeModelFor({}, 14, false), TreeModel::BroadleafLarge);
  EXPECT_EQ(treeModelFor({}, 6, false), TreeModel::BroadleafSmall);
  EXPECT_EQ(treeModelFor({}, 12, true), TreeModel::Park);
}

TEST(Vegetation, PlacesTreesRowsAndForestsOnTheGround) {
  TreeRecord tree;
  tree.osm_id = 1;
  tree.position = {5, 5};
  tree.tags.circumference_m = 1.0;
  TreeRowRecord row;
  row.osm_id = 2;
  row.points = {{0, -20}, {80, -20}};
  AreaRecord wood;
  wood.osm_id = 3;
  wood.kind = AreaKind::Forest;
  wood.polygons = {squareWithHole()};
  AreaRecord park = wood;
  park.kind = AreaKind::Park;
  VegetationStats stats;
  const auto trees = placeVegetation({tree}, {row}, {wood, park}, {},
                                     [](double x, double) { return x * 0.1; }, &stats);
  EXPECT_EQ(stats.mapped, 1u);
  EXPECT_EQ(stats.in_rows, 11u);
  EXPECT_GT(stats.in_forests, 100u);
  EXPECT_EQ(trees.size(), stats.mapped + stats.in_rows + stats.in_forests);
  EXPECT_NEAR(trees[0].height_m, treeHeightFromCircumference(1.0), 1e-5);
  for (const TreeInstance& t : trees) {
    EXPECT_NEAR(t.position.z, t.position.x * 0.1, 1e-3);
    EXPECT_GE(t.height_m, 4.0f);
    EXPECT_LE(t.height_m, 25.0f);
  }
  const auto again = placeVegetation({tree}, {row}, {wood, park}, {}, {});
  EXPECT_EQ(again.size(), trees.size());
  VegetationOptions capped;
  capped.max_total = 50;
  EXPECT_EQ(placeVegetation({tree}, {row}, {wood}, capped, {}).size(), 50u);
}

}  // namespace
}  // namespace polis
