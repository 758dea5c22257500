// Polygon-with-holes triangulation and footprint repair.
#include "city/triangulate.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "city/footprint.hpp"

namespace polis {
namespace {

double triangleArea(const Triangulation& t) {
  double sum = 0;
  for (const auto& tri : t.triangles) {
    const glm::dvec2 a = t.points[tri[0]], b = t.points[tri[1]], c = t.points[tri[2]];
    const double a2 = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    EXPECT_GT(a2, 0) << "triangle not counter-clockwise";
    sum += 0.5 * a2;
  }
  return sum;
}

TEST(Triangulate, SquareWithTwoHoles) {
  Polygon p{{{0, 0}, {30, 0}, {30, 20}, {0, 20}},
            {{{2, 2}, {2, 8}, {8, 8}, {8, 2}}, {{20, 10}, {20, 18}, {28, 18}, {28, 10}}}};
  Triangulation t;
  ASSERT_TRUE(triangulatePolygon(p, t));
  EXPECT_NEAR(triangleArea(t), 600 - 36 - 64, 1e-9);
  EXPECT_NEAR(triangleArea(t), footprint::area(p), 1e-9);
  // Every input vertex is used and keeps its source index.
  std::vector<bool> seen(12, false);
  for (int32_t s : t.source) {
    ASSERT_GE(s, 0);
    seen[static_cast<std::size_t>(s)] = true;
  }
  for (bool s : seen) EXPECT_TRUE(s);
}

TEST(Triangulate, ConcaveOutline) {
  Polygon l{{{0, 0}, {20, 0}, {20, 8}, {8, 8}, {8, 18}, {0, 18}}, {}};
  Triangulation t;
  ASSERT_TRUE(triangulatePolygon(l, t));
  EXPECT_NEAR(triangleArea(t), 20 * 8 + 8 * 10, 1e-9);
  EXPECT_EQ(t.triangles.size(), 4u);
}

TEST(Triangulate, ToleratesDuplicateAndCollinearNodes) {
  // Repeated nodes, a node in the middle of an edge, and the closing point repeated.
  Polygon p{{{0, 0}, {5, 0}, {5, 0}, {10, 0}, {10, 10}, {10, 10}, {0, 10}, {0, 5}, {0, 0}},
            {{{3, 3}, {3, 3}, {3, 7}, {7, 7}, {7, 5}, {7, 3}}}};
  Triangulation t;
  ASSERT_TRUE(triangulatePolygon(p, t));
  EXPECT_NEAR(triangleArea(t), 100 - 16, 1e-9);
}

TEST(Triangulate, HoleOrientationDoesNotMatter) {
  Polygon cw{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{{4, 4}, {4, 6}, {6, 6}, {6, 4}}}};
  Polygon ccw{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{{4, 4}, {6, 4}, {6, 6}, {4, 6}}}};
  Triangulation a, b;
  ASSERT_TRUE(triangulatePolygon(cw, a));
  ASSERT_TRUE(triangulatePolygon(ccw, b));
  EXPECT_NEAR(triangleArea(a), 96, 1e-9);
  EXPECT_NEAR(triangleArea(b), 96, 1e-9);
}

TEST(Triangulate, DegenerateInputFails) {
  Polygon line{{{0, 0}, {5, 0}, {10, 0}}, {}};
  Triangulation t;
  EXPECT_FALSE(triangulatePolygon(line, t));
}

TEST(FootprintRepair, RemovesDuplicatesCollinearNodesAndSpikes) {
  Polygon p{{{0, 0}, {0, 0}, {5, 0.0005}, {10, 0}, {10, 10}, {10, 15}, {10, 10.0000001}, {0, 10}},
            {}};
  std::vector<std::string> problems;
  ASSERT_TRUE(footprint::repairPolygon(p, problems));
  EXPECT_TRUE(problems.empty());
  EXPECT_EQ(p.outer.size(), 4u);
  EXPECT_NEAR(footprint::area(p), 100, 1e-3);
}

TEST(FootprintRepair, FixesOrientation) {
  Polygon p{{{0, 0}, {0, 10}, {10, 10}, {10, 0}}, {{{4, 4}, {6, 4}, {6, 6}, {4, 6}}}};
  std::vector<std::string> problems;
  ASSERT_TRUE(footprint::repairPolygon(p, problems));
  EXPECT_GT(footprint::signedArea2(p.outer), 0);
  EXPECT_LT(footprint::signedArea2(p.holes[0]), 0);
}

TEST(FootprintRepair, RejectsSelfIntersectionAndDropsBadHoles) {
  Polygon bowtie{{{0, 0}, {10, 10}, {10, 0}, {0, 10}}, {}};
  std::vector<std::string> problems;
  EXPECT_FALSE(footprint::repairPolygon(bowtie, problems));
  EXPECT_EQ(problems.size(), 1u);

  Polygon holes{{{0, 0}, {10, 0}, {10, 10}, {0, 10}},
                {{{20, 20}, {20, 22}, {22, 22}, {22, 20}},  // outside
                 {{8, 4}, {8, 6}, {12, 6}, {12, 4}},        // crosses the outline
                 {{2, 2}, {2, 4}, {4, 4}, {4, 2}}}};        // fine
  problems.clear();
  ASSERT_TRUE(footprint::repairPolygon(holes, problems));
  EXPECT_EQ(holes.holes.size(), 1u);
  EXPECT_EQ(problems.size(), 2u);
}

TEST(FootprintRepair, LargeRingsUseTheGrid) {
  // A 2,000-vertex star: simple; then one vertex moved across the ring: not simple.
  Ring star;
  for (int i = 0; i < 2000; ++i) {
    const double a = 2 * 3.14159265358979323846 * i / 2000;
    const double r = i % 2 ? 100 : 90;
    star.push_back({r * std::cos(a), r * std::sin(a)});
  }
  EXPECT_TRUE(footprint::ringsAreSimple({&star}));
  star[500] = {-95, 0};
  EXPECT_FALSE(footprint::ringsAreSimple({&star}));
}

TEST(FootprintBox, OrientedBoxOfARotatedRectangle) {
  const double c = std::cos(0.3), s = std::sin(0.3);
  Ring r;
  for (glm::dvec2 p :
       {glm::dvec2(0, 0), glm::dvec2(30, 0), glm::dvec2(30, 10), glm::dvec2(0, 10)}) {
    r.push_back({p.x * c - p.y * s + 100, p.x * s + p.y * c - 50});
  }
  const auto box = footprint::orientedBox(r);
  EXPECT_NEAR(box.long_m, 30, 1e-9);
  EXPECT_NEAR(box.short_m, 10, 1e-9);
  EXPECT_NEAR(std::abs(box.long_axis.x * c + box.long_axis.y * s), 1, 1e-9);
}

}  // namespace
}  // namespace polis
