// Turn arrows from turn:lanes on hand-made street graphs (local metres).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "city/ground_layers.hpp"

namespace polis {
namespace {

StreetWay road(int64_t id, std::vector<uint32_t> nodes, double width_m) {
  StreetWay way;
  way.osm_id = id;
  way.nodes = std::move(nodes);
  way.highway = "secondary";
  way.road_class = RoadClass::Secondary;
  way.width_m = width_m;
  way.lanes = 2;
  way.lanes_forward = 1;
  way.lanes_backward = 1;
  return way;
}

// A crossroads at (60, 0): the approach from the west, (0, 0) -> (60, 0), and roads north,
// south and east.
OsmImportResult crossroads(StreetWay approach) {
  OsmImportResult osm;
  for (const glm::dvec2 p : {glm::dvec2(0, 0), glm::dvec2(60, 0), glm::dvec2(60, 50),
                             glm::dvec2(60, -50), glm::dvec2(120, 0)}) {
    StreetNode node;
    node.osm_id = static_cast<int64_t>(osm.street_nodes.size()) + 1;
    node.position = p;
    osm.street_nodes.push_back(node);
  }
  osm.streets.push_back(std::move(approach));
  osm.streets.push_back(road(11, {1, 2}, 7));
  osm.streets.push_back(road(12, {1, 3}, 7));
  osm.streets.push_back(road(13, {1, 4}, 7));
  return osm;
}

// Marking triangle corners inside the lane of an east-pointing arrow: along it, less than
// 1.4 m to either side (lane dividers lie 1.5 m off the lane's centre).
std::vector<glm::dvec2> markingPointsInLane(const GroundMesh& mesh, const LaneArrow& a) {
  std::vector<glm::dvec2> out;
  for (const GroundDraw& d : mesh.draws) {
    if (d.layer != GroundLayer::Markings) continue;
    for (uint32_t i = d.first_index; i < d.first_index + d.index_count; ++i) {
      const glm::dvec2 q(mesh.vertices[mesh.indices[i]].position);
      if (q.x > a.base.x - 0.2 && q.x < a.tip.x + 0.01 && std::abs(q.y - a.tip.y) < 1.4)
        out.push_back(q);
    }
  }
  return out;
}

TEST(GroundArrows, ParsesTurnLaneValues) {
  EXPECT_EQ(parseTurnLane("left").arrows, kTurnLeft);
  EXPECT_EQ(parseTurnLane("through;right").arrows, kTurnThrough | kTurnRight);
  EXPECT_EQ(parseTurnLane(" Slight_Left ; through").arrows, kTurnSlightLeft | kTurnThrough);
  EXPECT_EQ(parseTurnLane("merge_to_right").arrows, kTurnMergeToRight);
  EXPECT_EQ(parseTurnLane("none").arrows, 0);
  EXPECT_EQ(parseTurnLane("").arrows, 0);
  EXPECT_FALSE(parseTurnLane("none").unknown);
  const TurnLaneValue odd = parseTurnLane("left;sideways");
  EXPECT_EQ(odd.arrows, kTurnLeft);
  EXPECT_TRUE(odd.unknown);
}

TEST(GroundArrows, ShapesPointTheirWay) {
  auto extent = [](uint16_t bits) {
    glm::dvec2 lo(1e9), hi(-1e9);
    double area = 0;
    for (const auto& t : arrowTriangles(bits)) {
      area += 0.5 * ((t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[2].x - t[0].x) * (t[1].y - t[0].y));
      for (const auto& p : t) lo = glm::min(lo, p), hi = glm::max(hi, p);
    }
    EXPECT_GT(area, 0.5) << bits;  // counter-clockwise and not degenerate
    return std::make_pair(lo, hi);
  };
  const auto [tl, th] = extent(kTurnThrough);
  EXPECT_NEAR(th.x, kArrowLengthM, 1e-3);
  EXPECT_NEAR(th.y, -tl.y, 1e-3);  // symmetric
  const auto [ll, lh] = extent(kTurnLeft);
  EXPECT_GT(lh.y, 1.0);     // the head reaches out to the left ...
  EXPECT_GT(ll.y, -0.2);    // ... and nothing to the right
  EXPECT_LT(lh.x, 4.0);     // no straight head
  const auto [rl, rh] = extent(kTurnRight | kTurnThrough);
  EXPECT_LT(rl.y, -1.0);
  EXPECT_NEAR(rh.x, kArrowLengthM, 1e-3);
  EXPECT_TRUE(arrowTriangles(0).empty());
}

TEST(GroundArrows, OneArrowPerLaneBeforeTheJunction) {
  StreetWay approach = road(10, {0, 1}, 9);
  approach.oneway = Oneway::Forward;
  approach.lanes = 3;
  approach.lanes_forward = 3;
  approach.lanes_backward = 0;
  approach.turn_lanes_forward = {"left", "through", "through;right"};
  const OsmImportResult osm = crossroads(approach);
  Diagnostics diagnostics;
  const GroundMesh mesh = buildGroundLayers(osm, diagnostics);
  EXPECT_EQ(diagnostics.count(), 0u);
  ASSERT_EQ(mesh.lane_arrows.size(), 3u);
  EXPECT_EQ(mesh.stats.lane_arrows, 3u);
  const uint16_t kinds[] = {kTurnLeft, kTurnThrough, kTurnThrough | kTurnRight};
  for (int lane = 0; lane < 3; ++lane) {
    const LaneArrow& a = mesh.lane_arrows[lane];
    SCOPED_TRACE(lane);
    EXPECT_EQ(a.way, 0u);
    EXPECT_TRUE(a.forward);
    EXPECT_EQ(a.lane, lane);
    EXPECT_EQ(a.arrows, kinds[lane]);
    // Travel runs east; the leftmost lane is the northern one, 3 m lanes.
    EXPECT_NEAR(a.direction.x, 1.0, 1e-9);
    EXPECT_NEAR(a.tip.y, 3.0 - 3.0 * lane, 1e-6);
    EXPECT_NEAR(a.base.y, a.tip.y, 1e-6);
    EXPECT_NEAR(a.tip.x - a.base.x, kArrowLengthM, 1e-6);
    // Before the stop line (junction radius 4.5 m + 1.5 m), a few metres back, not far.
    EXPECT_LT(a.tip.x, 60.0 - 6.0);
    EXPECT_GT(a.tip.x, 60.0 - 12.0);
    // Painted: marking triangles along the lane at the arrow, the left head to the north.
    const auto points = markingPointsInLane(mesh, a);
    ASSERT_FALSE(points.empty());
    double north = -1e9, south = 1e9;
    for (const auto& p : points) north = std::max(north, p.y - a.tip.y), south = std::min(south, p.y - a.tip.y);
    if (lane == 0) EXPECT_GT(north, 1.0);
    if (lane == 0) EXPECT_GT(south, -0.2);
    if (lane == 2) EXPECT_LT(south, -1.0);
    if (lane == 1) EXPECT_NEAR(north, -south, 0.01);
  }
}

TEST(GroundArrows, BackwardLanesPointAgainstTheNodeOrder) {
  // The approach drawn from the junction westwards: its backward lanes drive east, to the
  // junction at its first node.
  StreetWay approach = road(10, {1, 0}, 9);
  approach.lanes = 3;
  approach.lanes_forward = 1;
  approach.lanes_backward = 2;
  approach.turn_lanes_backward = {"left", "through;right"};
  approach.turn_lanes_forward = {"through"};  // ends at a dead end: no arrow
  OsmImportResult osm = crossroads(approach);
  Diagnostics diagnostics;
  const GroundMesh mesh = buildGroundLayers(osm, diagnostics);
  ASSERT_EQ(mesh.lane_arrows.size(), 2u);
  for (const LaneArrow& a : mesh.lane_arrows) {
    EXPECT_FALSE(a.forward);
    EXPECT_NEAR(a.direction.x, 1.0, 1e-9);
    EXPECT_GT(a.tip.x, a.base.x);
  }
  // Backward lanes lie left of the node order (south here), the leftmost nearest the centre
  // line at y = 1.5.
  EXPECT_EQ(mesh.lane_arrows[0].arrows, kTurnLeft);
  EXPECT_NEAR(mesh.lane_arrows[0].tip.y, 0.0, 1e-6);
  EXPECT_NEAR(mesh.lane_arrows[1].tip.y, -3.0, 1e-6);
}

TEST(GroundArrows, TooFewTurnLanesWarnAndPaintNothing) {
  StreetWay approach = road(10, {0, 1}, 9);
  approach.oneway = Oneway::Forward;
  approach.lanes = 3;
  approach.lanes_forward = 3;
  approach.lanes_backward = 0;
  approach.turn_lanes_forward = {"left", "right"};
  Diagnostics diagnostics;
  const GroundMesh mesh = buildGroundLayers(crossroads(approach), diagnostics);
  EXPECT_TRUE(mesh.lane_arrows.empty());
  ASSERT_EQ(diagnostics.count(), 1u);
  EXPECT_EQ(diagnostics.all()[0].where, "way 10");
}

TEST(GroundArrows, ExtraTurnLaneOfACycleLaneOnTheRightIsNotPainted) {
  // lanes=2 with turn:lanes=left|through| : the empty last entry is the cycle lane.
  StreetWay approach = road(10, {0, 1}, 7);
  approach.oneway = Oneway::Forward;
  approach.lanes_forward = 2;
  approach.lanes_backward = 0;
  approach.turn_lanes_forward = {"left", "through", "right"};
  Diagnostics diagnostics;
  const GroundMesh mesh = buildGroundLayers(crossroads(approach), diagnostics);
  EXPECT_EQ(diagnostics.count(), 0u);
  ASSERT_EQ(mesh.lane_arrows.size(), 2u);
  EXPECT_EQ(mesh.lane_arrows[0].arrows, kTurnLeft);
  EXPECT_EQ(mesh.lane_arrows[1].arrows, kTurnThrough);
  EXPECT_NEAR(mesh.lane_arrows[1].tip.y, -1.75, 1e-6);
}

}  // namespace
}  // namespace polis
