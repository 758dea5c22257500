#include "city/height_estimator.hpp"

#include <gtest/gtest.h>

#include "city/building_spec.hpp"

namespace polis {
namespace {

BuildingRecord square(int64_t id, double cx, double cy, double side, const std::string& type) {
  BuildingRecord r;
  r.osm_id = id;
  r.building_type = type;
  const double h = side / 2;
  r.polygons.push_back({{{cx - h, cy - h}, {cx + h, cy - h}, {cx + h, cy + h}, {cx - h, cy + h}}, {}});
  return r;
}

TEST(HeightEstimator, TaggedTotalHeightUsesHeightThenLevels) {
  BuildingRecord r = square(1, 0, 0, 10, "yes");
  EXPECT_FALSE(taggedTotalHeight(r));
  r.levels = 4;
  EXPECT_DOUBLE_EQ(*taggedTotalHeight(r), 12.0);
  r.roof_levels = 1;
  EXPECT_DOUBLE_EQ(*taggedTotalHeight(r), 15.0);
  r.height_m = 20;
  EXPECT_DOUBLE_EQ(*taggedTotalHeight(r), 20.0);
}

TEST(HeightEstimator, FollowsTheNeighbourhoodNotTheTypeDefault) {
  // A district of 21 m apartment blocks west, 6 m houses east, 2 km apart.
  std::vector<BuildingRecord> records;
  int64_t id = 1;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      records.push_back(square(id++, i * 30.0, j * 30.0, 20, "apartments"));
      records.back().height_m = 21;
      records.push_back(square(id++, 2000 + i * 20.0, j * 20.0, 10, "house"));
      records.back().height_m = 6;
    }
  records.push_back(square(9001, 135, 135, 20, "apartments"));   // untagged, in the blocks
  records.push_back(square(9002, 2090, 90, 10, "house"));        // untagged, among houses
  const size_t n = estimateMissingHeights(records, {.storey_jitter = false});
  EXPECT_EQ(n, 2u);
  EXPECT_NEAR(*records[records.size() - 2].height_m, 21.0, 0.01);
  EXPECT_NEAR(*records.back().height_m, 6.0, 0.01);
  EXPECT_NE(defaultHeightForType("apartments"), 21.0) << "the test must distinguish the baseline";
}

TEST(HeightEstimator, DeterministicJitterOfAtMostOneStorey) {
  std::vector<HeightSample> known;
  std::vector<double> heights;
  for (int i = 0; i < 50; ++i) {
    known.push_back({i + 1, {i * 10.0, 0}, 100, "yes"});
    heights.push_back(15);
  }
  HeightEstimator estimator(known, heights);
  bool varied = false;
  for (int64_t id = 1000; id < 1040; ++id) {
    const HeightSample q{id, {250, 5}, 100, "yes"};
    const double h = estimator.estimate(q);
    EXPECT_DOUBLE_EQ(h, estimator.estimate(q)) << "same input, same height";
    EXPECT_LE(std::abs(h - 15), kLevelHeightM + 1e-9);
    varied |= h != 15;
  }
  EXPECT_TRUE(varied);
}

TEST(HeightEstimator, NoNeighboursFallsBackToTypeDefaultAndClampsByType) {
  HeightEstimator empty({}, {}, {.storey_jitter = false});
  EXPECT_DOUBLE_EQ(empty.estimate({1, {0, 0}, 50, "church"}), defaultHeightForType("church"));
  // A garage among towers stays a garage.
  std::vector<HeightSample> towers;
  std::vector<double> heights;
  for (int i = 0; i < 10; ++i) {
    towers.push_back({i + 1, {i * 20.0, 0}, 400, "garage"});
    heights.push_back(60);
  }
  HeightEstimator estimator(towers, heights, {.storey_jitter = false});
  EXPECT_LE(estimator.estimate({99, {50, 10}, 20, "garage"}), heightRangeForType("garage").second);
}

// Degenerate inputs: no known building at all, one, and a neighbour limit of zero.
TEST(HeightEstimator, EmptyAndTinyInputsGiveTypeHeights) {
  HeightSample query{42, {5, 5}, 100, "house"};
  const HeightEstimator none({}, {});
  EXPECT_GT(none.estimate(query), 0.0);
  const HeightEstimator one({{1, {0, 0}, 100, "house"}}, {7.0});
  EXPECT_GT(one.estimate(query), 0.0);
  HeightEstimatorOptions zero;
  zero.max_neighbours = 0;
  const HeightEstimator limited({{1, {0, 0}, 100, "house"}, {2, {10, 0}, 100, "house"}}, {7.0, 9.0},
                                zero);
  const double h = limited.estimate(query);
  EXPECT_GT(h, 0.0);
  EXPECT_LT(h, 30.0);
}

}  // namespace
}  // namespace polis
