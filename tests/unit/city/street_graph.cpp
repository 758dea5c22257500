// Street graph adjacency: incidences, road degrees, junctions and their radii.
#include "city/street_graph.hpp"

#include <gtest/gtest.h>

namespace polis {
namespace {

StreetWay way(int64_t id, RoadClass road_class, double width, std::vector<uint32_t> nodes) {
  StreetWay w;
  w.osm_id = id;
  w.road_class = road_class;
  w.width_m = width;
  w.nodes = std::move(nodes);
  return w;
}

TEST(StreetGraph, DegreesJunctionsAndRadii) {
  // 0 - 1 - 2 west-east, 1 - 3 a branch, 2 - 4 a footway, 4 - 5 a tunnel, 6 out of range.
  std::vector<StreetWay> streets = {
      way(1, RoadClass::Primary, 7.0, {0, 1, 2}),  way(2, RoadClass::Residential, 6.0, {1, 3}),
      way(3, RoadClass::Footway, 2.0, {2, 4}),     way(4, RoadClass::Residential, 6.0, {4, 5}),
      way(5, RoadClass::Residential, 6.0, {5, 9}),
  };
  streets[3].tunnel = true;
  const StreetGraph g = buildStreetGraph(streets, 6);
  EXPECT_EQ(g.road_degree[0], 1);
  EXPECT_EQ(g.road_degree[1], 3);
  EXPECT_TRUE(g.isJunction(1));
  EXPECT_EQ(g.road_degree[2], 1) << "footways do not make junctions";
  EXPECT_EQ(g.road_degree[4], 0) << "nor do tunnels";
  EXPECT_FLOAT_EQ(g.road_half_width_m[1], 3.5f);
  ASSERT_EQ(g.at(1).size(), 2u);
  EXPECT_EQ(g.at(1)[0].way, 0u);
  EXPECT_EQ(g.at(1)[0].index, 1u);
  EXPECT_EQ(g.at(1)[1].way, 1u);
  EXPECT_EQ(g.at(2).size(), 2u) << "the footway is still an incidence";
  EXPECT_EQ(g.at(5).size(), 1u) << "way 5 references node 9 and is ignored";
}

TEST(StreetGraph, ClosedWayCountsBothEnds) {
  const std::vector<StreetWay> streets = {way(1, RoadClass::Tertiary, 6.0, {0, 1, 2, 0})};
  const StreetGraph g = buildStreetGraph(streets, 3);
  EXPECT_EQ(g.road_degree[0], 2) << "a roundabout's closing node continues the road";
  EXPECT_FALSE(g.isJunction(0));
}

}  // namespace
}  // namespace polis
