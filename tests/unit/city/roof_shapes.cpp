// Every roof shape on representative footprints: closed solids, right heights, right facing.
#include <gtest/gtest.h>

#include <cmath>
#include <iterator>
#include <optional>
#include <string>

#include "city/city_builder.hpp"
#include "mesh_checks.hpp"

namespace polis {
namespace {

constexpr double kBase = 0;
constexpr double kEaves = 6;
constexpr double kRidge = 10;

Polygon translated(Polygon p, glm::dvec2 by) {
  for (auto& v : p.outer) v += by;
  for (auto& h : p.holes)
    for (auto& v : h) v += by;
  return p;
}

// Far from the origin on purpose: the builder must keep precision there.
const glm::dvec2 kWhere(1523.25, -2210.5);

Polygon rectangle() { return translated({{{0, 0}, {20, 0}, {20, 10}, {0, 10}}, {}}, kWhere); }
Polygon lShape() {
  return translated({{{0, 0}, {20, 0}, {20, 8}, {8, 8}, {8, 18}, {0, 18}}, {}}, kWhere);
}
Polygon courtyard() {
  return translated(
      {{{0, 0}, {30, 0}, {30, 20}, {0, 20}}, {{{10, 7}, {10, 13}, {20, 13}, {20, 7}}}}, kWhere);
}
Polygon tower() {
  Polygon p;
  for (int i = 0; i < 24; ++i) {
    const double a = 2 * 3.14159265358979323846 * i / 24;
    p.outer.push_back({6 * std::cos(a), 6 * std::sin(a)});
  }
  return translated(p, kWhere);
}

struct Result {
  CityMesh mesh;
  Diagnostics diagnostics;
  CityBuildStats stats;
  bool built = false;
};

BuildingSpec specFor(RoofShape shape) {
  BuildingSpec spec;
  spec.base_m = kBase;
  spec.wall_top_m = kEaves;
  spec.roof_top_m = shape == RoofShape::Flat ? kEaves : kRidge;
  spec.roof_shape = shape;
  spec.levels = 2;
  return spec;
}

void build(Result& r, const Polygon& polygon, const BuildingSpec& spec) {
  BuildingRecord record;
  record.osm_id = 7;
  record.polygons = {polygon};
  r.built = appendBuilding(record, spec, 0, r.mesh, "test way 7", r.diagnostics, &r.stats);
}

std::size_t edgeCount(const Polygon& p) {
  std::size_t n = p.outer.size();
  for (const auto& h : p.holes) n += h.size();
  return n;
}

double footprintArea(const Polygon& p) {
  auto ring = [](const Ring& r) {
    double a = 0;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const auto& u = r[i];
      const auto& v = r[(i + 1) % r.size()];
      a += u.x * v.y - u.y * v.x;
    }
    return 0.5 * std::abs(a);
  };
  double a = ring(p.outer);
  for (const auto& h : p.holes) a -= ring(h);
  return a;
}

using Case = std::tuple<RoofShape, int>;
const RoofShape kAllShapes[] = {RoofShape::Flat,       RoofShape::Gabled,    RoofShape::Hipped,
                                RoofShape::HalfHipped, RoofShape::Pyramidal, RoofShape::Skillion,
                                RoofShape::Gambrel,    RoofShape::Mansard,   RoofShape::Saltbox,
                                RoofShape::Dome,       RoofShape::Onion,     RoofShape::Round,
                                RoofShape::Cone};
static_assert(std::size(kAllShapes) == kRoofShapeCount);
const char* kFootprints[] = {"rectangle", "l_shape", "courtyard", "tower"};
Polygon footprintOf(int i) {
  switch (i) {
    case 0:
      return rectangle();
    case 1:
      return lShape();
    case 2:
      return courtyard();
    default:
      return tower();
  }
}

class RoofShapes : public ::testing::TestWithParam<Case> {};

TEST_P(RoofShapes, ClosedSolidWithRightHeights) {
  const auto [shape, fp] = GetParam();
  const Polygon polygon = footprintOf(fp);
  Result r;
  build(r, polygon, specFor(shape));
  ASSERT_TRUE(r.built);
  const bool radial =
      shape == RoofShape::Dome || shape == RoofShape::Onion || shape == RoofShape::Cone;
  const bool expect_fallback = radial && !polygon.holes.empty();
  EXPECT_EQ(r.stats.roof_fallbacks, expect_fallback ? 1u : 0u);
  EXPECT_EQ(r.diagnostics.count("roof-fallback"), expect_fallback ? 1u : 0u);
  EXPECT_EQ(r.diagnostics.count(), expect_fallback ? 1u : 0u);

  const test::MeshReport report = test::checkMesh(r.mesh);
  EXPECT_EQ(report.open_edges, 0u);
  EXPECT_EQ(report.inverted, 0u);
  EXPECT_EQ(report.non_finite, 0u);
  EXPECT_NEAR(report.min_z, kBase, 1e-3);
  const double top = (shape == RoofShape::Flat || expect_fallback) ? kEaves : kRidge;
  EXPECT_NEAR(report.max_z, top, 0.01);

  const double area = footprintArea(polygon);
  EXPECT_GT(report.volume, area * (kEaves - kBase) * 0.999);
  const double bulge = shape == RoofShape::Onion ? 1.5 : 1.0;  // onions overhang their drum
  EXPECT_LT(report.volume, area * (top - kBase) * bulge * 1.001 + 1e-6);

  EXPECT_EQ(r.mesh.facades.size(), edgeCount(polygon));
  for (const auto& f : r.mesh.facades) {
    EXPECT_NEAR(glm::length(f.normal), 1.0f, 1e-5f);
    EXPECT_FLOAT_EQ(f.normal.z, 0.0f);
    EXPECT_NEAR(f.height_m, kEaves - kBase, 1e-9);
  }
}

// Roof vertices: the builder marks them with facade_uv = -1; gable walls are vertical.
std::vector<CityVertex> roofVertices(const CityMesh& mesh) {
  std::vector<CityVertex> out;
  for (const auto& v : mesh.vertices) {
    if (v.facade_uv.x < 0 && v.normal.z > 0.05f) out.push_back(v);
  }
  return out;
}

BuildingSpec withDirection(RoofShape shape, std::optional<double> direction,
                           RoofOrientation orientation = RoofOrientation::Unspecified) {
  BuildingSpec spec = specFor(shape);
  spec.roof_direction_deg = direction;
  spec.roof_orientation = orientation;
  return spec;
}

TEST(RoofDirection, SkillionSlopeFacesTheGivenDirection) {
  struct Expect {
    double direction;
    glm::dvec2 facing;
  };
  for (const Expect e : {Expect{90, {1, 0}}, Expect{0, {0, 1}}, Expect{270, {-1, 0}},
                         Expect{180, {0, -1}}, Expect{45, {0.7071, 0.7071}}}) {
    Result r;
    build(r, rectangle(), withDirection(RoofShape::Skillion, e.direction));
    const auto roof = roofVertices(r.mesh);
    ASSERT_FALSE(roof.empty());
    // Every roof face tilts toward the direction...
    for (const auto& v : roof) {
      const glm::dvec2 n(v.normal.x, v.normal.y);
      EXPECT_GT(glm::dot(glm::normalize(n), e.facing), 0.999) << "direction " << e.direction;
    }
    // ...so the low eaves lie on that side: the lowest roof vertex is furthest along it.
    const CityVertex* low = &roof[0];
    const CityVertex* high = &roof[0];
    for (const auto& v : roof) {
      if (v.position.z < low->position.z) low = &v;
      if (v.position.z > high->position.z) high = &v;
    }
    const glm::dvec2 dp(low->position.x - high->position.x, low->position.y - high->position.y);
    EXPECT_GT(glm::dot(dp, e.facing), 0) << "direction " << e.direction;
    EXPECT_NEAR(low->position.z, kEaves, 1e-3);
    EXPECT_NEAR(high->position.z, kRidge, 1e-3);
  }
}

TEST(RoofDirection, GabledRidgeRunsAlongTheLongerSideUnlessAcross) {
  const double centre_x = kWhere.x + 10, centre_y = kWhere.y + 5;
  Result along;
  build(along, rectangle(), specFor(RoofShape::Gabled));
  Result across;
  build(across, rectangle(),
        withDirection(RoofShape::Gabled, std::nullopt, RoofOrientation::Across));
  Result faced;  // slopes facing north and south: ridge east-west, as "along" here
  build(faced, rectangle(), withDirection(RoofShape::Gabled, 0.0));
  int ridge_points = 0;
  for (const auto& v : roofVertices(along.mesh)) {
    if (v.position.z > kRidge - 1e-3) {
      EXPECT_NEAR(v.position.y, centre_y, 1e-3);
      ++ridge_points;
    }
  }
  for (const auto& v : roofVertices(faced.mesh)) {
    if (v.position.z > kRidge - 1e-3) {
      EXPECT_NEAR(v.position.y, centre_y, 1e-3);
      ++ridge_points;
    }
  }
  for (const auto& v : roofVertices(across.mesh)) {
    if (v.position.z > kRidge - 1e-3) {
      EXPECT_NEAR(v.position.x, centre_x, 1e-3);
      ++ridge_points;
    }
  }
  EXPECT_GE(ridge_points, 6);
}

TEST(RoofShapesDetail, HippedRectangleHasARidgeBetweenTheHips) {
  Result r;
  build(r, rectangle(), specFor(RoofShape::Hipped));
  float min_x = 1e9f, max_x = -1e9f;
  for (const auto& v : roofVertices(r.mesh)) {
    if (v.position.z < kRidge - 1e-3) continue;
    EXPECT_NEAR(v.position.y, kWhere.y + 5, 1e-3);
    min_x = std::min(min_x, v.position.x);
    max_x = std::max(max_x, v.position.x);
  }
  EXPECT_NEAR(min_x, kWhere.x + 5, 1e-3);  // hips at 45 degrees in plan
  EXPECT_NEAR(max_x, kWhere.x + 15, 1e-3);
}

TEST(RoofShapesDetail, PyramidalApexOverTheCentroid) {
  Result r;
  build(r, rectangle(), specFor(RoofShape::Pyramidal));
  for (const auto& v : roofVertices(r.mesh)) {
    if (v.position.z < kRidge - 1e-3) continue;
    EXPECT_NEAR(v.position.x, kWhere.x + 10, 1e-3);
    EXPECT_NEAR(v.position.y, kWhere.y + 5, 1e-3);
  }
}

TEST(RoofShapesDetail, MansardHasAFlatTop) {
  Result r;
  build(r, courtyard(), specFor(RoofShape::Mansard));
  std::size_t flat_top = 0;
  for (const auto& v : roofVertices(r.mesh)) {
    if (v.position.z > kRidge - 1e-3 && v.normal.z > 0.999f) ++flat_top;
  }
  EXPECT_GE(flat_top, 8u);
}

TEST(RoofShapesDetail, RaisedBaseStaysClosed) {
  BuildingSpec spec = specFor(RoofShape::Gabled);
  spec.base_m = 3;  // a building part on pillars: the floor is visible
  Result r;
  build(r, lShape(), spec);
  const auto report = test::checkMesh(r.mesh);
  EXPECT_EQ(report.open_edges, 0u);
  EXPECT_EQ(report.inverted, 0u);
  EXPECT_NEAR(report.min_z, 3.0f, 1e-4);
  EXPECT_GT(report.volume, 0);
}

TEST(RoofShapesDetail, RoofOnlyPartHasNoWalls) {
  BuildingSpec spec = specFor(RoofShape::Dome);
  spec.base_m = spec.wall_top_m = 6;  // building:part=roof, min_height = height - roof:height
  Result r;
  build(r, tower(), spec);
  EXPECT_TRUE(r.mesh.facades.empty());
  const auto report = test::checkMesh(r.mesh);
  EXPECT_EQ(report.open_edges, 0u);
  EXPECT_GT(report.volume, 0);
}

TEST(RoofShapesDetail, WallsCarryFacadeCoordinates) {
  Result r;
  build(r, rectangle(), specFor(RoofShape::Flat));
  ASSERT_EQ(r.mesh.facades.size(), 4u);
  EXPECT_DOUBLE_EQ(r.mesh.facades[0].width_m, 20);
  EXPECT_NEAR(r.mesh.facades[0].normal.y, -1.0f, 1e-6f);  // south wall faces south
  float max_u = 0, max_v = 0;
  for (const auto& v : withWallTriangles(r.mesh).vertices) {
    max_u = std::max(max_u, v.facade_uv.x);
    max_v = std::max(max_v, v.facade_uv.y);
  }
  EXPECT_FLOAT_EQ(max_u, 20.0f);
  EXPECT_FLOAT_EQ(max_v, static_cast<float>(kEaves - kBase));
}

TEST(RoofShapesDetail, CourtyardWallsFaceIntoTheCourtyard) {
  Result r;
  build(r, courtyard(), specFor(RoofShape::Flat));
  ASSERT_EQ(r.mesh.facades.size(), 8u);
  const glm::dvec2 centre = kWhere + glm::dvec2(15, 10);
  for (std::size_t i = 4; i < 8; ++i) {
    const auto& f = r.mesh.facades[i];
    const glm::dvec2 mid = glm::dvec2(f.origin) + f.direction * (0.5 * f.width_m);
    EXPECT_GT(glm::dot(glm::dvec2(f.normal), centre - mid), 0) << "hole wall " << i;
  }
}

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  std::string name(roofShapeName(std::get<0>(info.param)));
  for (auto& c : name)
    if (c == '-') c = '_';
  return name + "_" + kFootprints[std::get<1>(info.param)];
}

INSTANTIATE_TEST_SUITE_P(AllShapes, RoofShapes,
                         ::testing::Combine(::testing::ValuesIn(kAllShapes),
                                            ::testing::Range(0, 4)),
                         caseName);

}  // namespace
}  // namespace polis
