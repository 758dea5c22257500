// Random star-shaped and concave footprints, with and without courtyards, for every roof
// shape: never a crash, a NaN, an open or inverted solid, or a vertex outside the height range.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "city/city_builder.hpp"
#include "mesh_checks.hpp"

namespace polis {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kPolygonsPerShape = 150;

// Star-shaped about the origin: sorted angles, random radii; spiky when `spread` is large.
Ring randomStar(std::mt19937& rng, int vertices, double radius, double spread) {
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<double> angles;
  for (int i = 0; i < vertices; ++i) angles.push_back(2 * kPi * unit(rng));
  std::sort(angles.begin(), angles.end());
  Ring ring;
  for (double a : angles) {
    const double r = radius * (1 - spread * unit(rng));
    ring.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return ring;
}

// Orthogonal concave outlines like city blocks: a comb of random teeth.
Ring randomComb(std::mt19937& rng) {
  std::uniform_int_distribution<int> teeth_count(2, 5);
  std::uniform_real_distribution<double> len(3, 12);
  const int teeth = teeth_count(rng);
  Ring ring{{0, 0}};
  double x = 0;
  std::vector<glm::dvec2> top;
  for (int t = 0; t < teeth; ++t) {
    const double w = len(rng), gap = len(rng), h = len(rng) + 6;
    top.push_back({x, h});
    top.push_back({x + w, h});
    x += w;
    if (t + 1 < teeth) {
      top.push_back({x, 5});
      top.push_back({x + gap, 5});
      x += gap;
    }
  }
  ring.push_back({x, 0});
  for (auto it = top.rbegin(); it != top.rend(); ++it) ring.push_back(*it);
  return ring;
}

// Real outlines: no edge shorter than 30 cm, no corner sharper than 8 degrees. Finer features
// than that fall under the checker's 1 mm weld and would be reported as false seams.
bool plausible(const Ring& ring) {
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec2 a = ring[(i + n - 1) % n], v = ring[i], b = ring[(i + 1) % n];
    if (glm::length(b - v) < 0.3) return false;
    const double c = glm::dot(glm::normalize(a - v), glm::normalize(b - v));
    if (c > std::cos(8 * kPi / 180)) return false;
  }
  return true;
}

Polygon randomFootprint(std::mt19937& rng, int i) {
  std::uniform_real_distribution<double> rot(0, 2 * kPi);
  std::uniform_int_distribution<int> count(3, 40);
  Polygon p;
  switch (i % 4) {
    case 0:  // near-convex
      do p.outer = randomStar(rng, count(rng), 15, 0.2);
      while (!plausible(p.outer));
      break;
    case 1:  // spiky
      do p.outer = randomStar(rng, count(rng), 15, 0.7);
      while (!plausible(p.outer));
      break;
    case 2:
      p.outer = randomComb(rng);
      break;
    default: {
      do p.outer = randomStar(rng, count(rng), 20, 0.25);
      while (!plausible(p.outer));
      // A courtyard well inside the smallest radius.
      Ring hole;
      do hole = randomStar(rng, std::max(3, count(rng) / 3), 6, 0.3);
      while (!plausible(hole));
      std::reverse(hole.begin(), hole.end());
      p.holes.push_back(hole);
      break;
    }
  }
  // Rotate, and move off the origin so the builder's local frame is exercised. Not kilometres:
  // at 3 km float32 steps are 0.24 mm, and vertices that legitimately lie closer than that
  // (cuts near a corner) would merge and read as seams.
  const double a = rot(rng), c = std::cos(a), s = std::sin(a);
  auto place = [&](Ring& r) {
    for (auto& v : r) v = glm::dvec2(v.x * c - v.y * s + 250.5, v.x * s + v.y * c - 170.25);
  };
  place(p.outer);
  for (auto& h : p.holes) place(h);
  return p;
}

class RoofStress : public ::testing::TestWithParam<int> {};

TEST_P(RoofStress, RandomFootprints) {
  const auto shape = static_cast<RoofShape>(GetParam());
  std::mt19937 rng(1234u + static_cast<unsigned>(GetParam()));
  std::uniform_real_distribution<double> dir(0, 360);
  std::size_t fallbacks = 0;
  const bool radial =
      shape == RoofShape::Dome || shape == RoofShape::Onion || shape == RoofShape::Cone;
  for (int i = 0; i < kPolygonsPerShape; ++i) {
    BuildingRecord record;
    record.osm_id = i;
    record.polygons = {randomFootprint(rng, i)};
    BuildingSpec spec;
    spec.base_m = i % 3 == 0 ? 2.0 : 0.0;
    spec.wall_top_m = 9;
    spec.roof_top_m = shape == RoofShape::Flat ? 9 : 14;
    spec.roof_shape = shape;
    if (i % 2) spec.roof_direction_deg = dir(rng);
    if (i % 5 == 0) spec.roof_orientation = RoofOrientation::Across;
    CityMesh mesh;
    Diagnostics diagnostics;
    CityBuildStats stats;
    const bool built = appendBuilding(record, spec, 0, mesh, "stress", diagnostics, &stats);
    if (!built) continue;  // a random spiky star may self-intersect after cleaning: skipped
    fallbacks += stats.roof_fallbacks;
    const auto report = test::checkMesh(mesh);
    SCOPED_TRACE("polygon " + std::to_string(i));
    EXPECT_EQ(report.non_finite, 0u);
    EXPECT_EQ(report.open_edges, 0u);
    EXPECT_EQ(report.inverted, 0u);
    EXPECT_GT(report.volume, 0);
    EXPECT_GE(report.min_z, spec.base_m - 1e-3);
    EXPECT_LE(report.max_z, spec.roof_top_m + 1e-3);
    if (stats.roof_fallbacks == 0) {
      EXPECT_NEAR(report.max_z, spec.roof_top_m, 0.01);
    }
  }
  // Radial shapes fall back on every courtyard footprint (a quarter of them), nothing else may.
  EXPECT_LE(fallbacks, radial ? static_cast<std::size_t>(kPolygonsPerShape / 4) : 0u);
}

INSTANTIATE_TEST_SUITE_P(AllShapes, RoofStress, ::testing::Range(0, kRoofShapeCount),
                         [](const ::testing::TestParamInfo<int>& info) {
                           std::string name(roofShapeName(static_cast<RoofShape>(info.param)));
                           for (auto& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

}  // namespace
}  // namespace polis
