// Ground layers on the hand-written street scenes (tests/data/osm/streets_*.osm, local metres).
#include "city/ground_layers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>
#include <polyclipping/clipper.hpp>
#include <vector>

namespace polis {
namespace {

const std::filesystem::path kOsmDir = std::filesystem::path(POLIS_TEST_DATA_DIR) / "osm";
constexpr double kPi = std::numbers::pi;

struct Scene {
  OsmImportResult osm;
  GroundMesh mesh;
};

Scene build(const char* file, const GroundLayerOptions& options = {}) {
  Scene scene;
  Diagnostics diagnostics;
  scene.osm = importOsm(kOsmDir / file, {}, diagnostics);
  EXPECT_EQ(diagnostics.count(), 0u) << file;
  scene.mesh = buildGroundLayers(scene.osm, diagnostics, options);
  EXPECT_EQ(diagnostics.count(), 0u) << file;
  return scene;
}

const GroundDraw* drawOf(const GroundMesh& mesh, GroundLayer layer, GroundMaterial material) {
  for (const auto& d : mesh.draws) {
    if (d.layer == layer && d.material == material) return &d;
  }
  return nullptr;
}

using Triangle = std::array<glm::dvec3, 3>;

std::vector<Triangle> trianglesOf(const GroundMesh& mesh, const GroundDraw& d) {
  std::vector<Triangle> out;
  for (uint32_t i = d.first_index; i + 2 < d.first_index + d.index_count + 0u; i += 3) {
    out.push_back({glm::dvec3(mesh.vertices[mesh.indices[i]].position),
                   glm::dvec3(mesh.vertices[mesh.indices[i + 1]].position),
                   glm::dvec3(mesh.vertices[mesh.indices[i + 2]].position)});
  }
  return out;
}

double signedArea2d(const Triangle& t) {
  return 0.5 * ((t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[2].x - t[0].x) * (t[1].y - t[0].y));
}

double triangleArea(const std::vector<Triangle>& triangles) {
  double sum = 0;
  for (const auto& t : triangles) sum += signedArea2d(t);
  return sum;
}

ClipperLib::Paths clipperPaths(const std::vector<Triangle>& triangles) {
  ClipperLib::Paths paths;
  for (const auto& t : triangles) {
    ClipperLib::Path path;
    for (const auto& p : t) path.push_back({std::llround(p.x * 1e4), std::llround(p.y * 1e4)});
    paths.push_back(path);
  }
  return paths;
}

double pathsArea(const ClipperLib::Paths& paths) {
  double sum = 0;
  for (const auto& p : paths) sum += ClipperLib::Area(p);
  return sum * 1e-8;
}

// Area covered by the union of the triangles (overlaps counted once).
double unionArea(const std::vector<Triangle>& triangles) {
  ClipperLib::Clipper clipper;
  clipper.AddPaths(clipperPaths(triangles), ClipperLib::ptSubject, true);
  ClipperLib::Paths out;
  clipper.Execute(ClipperLib::ctUnion, out, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  return pathsArea(out);
}

double intersectionArea(const std::vector<Triangle>& a, const std::vector<Triangle>& b) {
  ClipperLib::Clipper clipper;
  clipper.AddPaths(clipperPaths(a), ClipperLib::ptSubject, true);
  clipper.AddPaths(clipperPaths(b), ClipperLib::ptClip, true);
  ClipperLib::Paths out;
  clipper.Execute(ClipperLib::ctIntersection, out, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  return pathsArea(out);
}

// Markings are quads (4 vertices, 6 indices each); their corners in order.
struct Quad {
  std::array<glm::dvec3, 4> corners;
  glm::dvec2 centre() const {
    glm::dvec2 c(0);
    for (const auto& p : corners) c += glm::dvec2(p) * 0.25;
    return c;
  }
  // Lengths of the two edge directions, and the unit direction of the longer one.
  double along() const { return glm::length(glm::dvec2(corners[1] - corners[0])); }
  double across() const { return glm::length(glm::dvec2(corners[3] - corners[0])); }
  glm::dvec2 longAxis() const {
    const glm::dvec2 e = along() >= across() ? glm::dvec2(corners[1] - corners[0])
                                             : glm::dvec2(corners[3] - corners[0]);
    return glm::normalize(e);
  }
};

std::vector<Quad> markingQuads(const GroundMesh& mesh) {
  std::vector<Quad> quads;
  const GroundDraw* d = drawOf(mesh, GroundLayer::Markings, GroundMaterial::MarkingWhite);
  if (!d) return quads;
  for (uint32_t i = d->first_index; i < d->first_index + d->index_count; i += 6) {
    Quad q;
    const uint32_t base = mesh.indices[i];  // quads index 0,1,2,0,2,3 from their first vertex
    for (int k = 0; k < 4; ++k) q.corners[k] = glm::dvec3(mesh.vertices[base + k].position);
    quads.push_back(q);
  }
  return quads;
}

void expectNoOverlapAndExactArea(const GroundMesh& mesh, const GroundDraw& draw) {
  const auto triangles = trianglesOf(mesh, draw);
  const double sum = triangleArea(triangles);
  EXPECT_NEAR(sum, draw.area_m2, draw.area_m2 * 1e-4) << "triangles cover the union exactly";
  EXPECT_NEAR(unionArea(triangles), sum, sum * 1e-4) << "no two triangles overlap";
  for (const auto& t : triangles) EXPECT_GT(signedArea2d(t), -1e-9) << "counter-clockwise";
}

TEST(GroundLayers, TJunctionIsOnePolygonWithoutOverlaps) {
  const Scene s = build("streets_t_junction.osm");
  const GroundDraw* road = drawOf(s.mesh, GroundLayer::Roads, GroundMaterial::Asphalt);
  ASSERT_NE(road, nullptr);
  EXPECT_EQ(road->polygon_count, 1u);
  expectNoOverlapAndExactArea(s.mesh, *road);
  // 100 x 6 m with two round caps, plus the 57 m of the branch outside it with one cap.
  const double expected = 100 * 6 + kPi * 9 + 57 * 6 + kPi * 9 / 2;
  EXPECT_NEAR(road->area_m2, expected, expected * 0.005);
}

TEST(GroundLayers, CrossroadsIsOnePolygonWithoutOverlaps) {
  const Scene s = build("streets_crossroads.osm");
  const GroundDraw* road = drawOf(s.mesh, GroundLayer::Roads, GroundMaterial::Asphalt);
  ASSERT_NE(road, nullptr);
  EXPECT_EQ(road->polygon_count, 1u);
  expectNoOverlapAndExactArea(s.mesh, *road);
  // Secondary 100 x 7 m and residential 100 x 6 m, each with two caps, sharing 7 x 6 m.
  const double expected = 700 + kPi * 3.5 * 3.5 + 600 + kPi * 9 - 42;
  EXPECT_NEAR(road->area_m2, expected, expected * 0.005);
  // Centre lines stop outside the junction.
  const auto quads = markingQuads(s.mesh);
  EXPECT_GT(quads.size(), 10u);
  for (const auto& q : quads) {
    const glm::dvec2 c = q.centre();
    EXPECT_FALSE(std::abs(c.x) < 4.0 && std::abs(c.y) < 4.0) << c.x << ", " << c.y;
  }
}

TEST(GroundLayers, CrossingStripesAtTaggedNodesAcrossTheRoad) {
  const Scene s = build("streets_crossings.osm");
  const auto quads = markingQuads(s.mesh);
  // Zebras at the tagged node (x=50), at the node shared with a footway=crossing (x=30) and
  // where a footway=crossing crosses without a shared node (x=80).
  for (const double x : {30.0, 50.0, 80.0}) {
    int bars = 0;
    double lo = 1e9, hi = -1e9;
    for (const auto& q : quads) {
      const glm::dvec2 c = q.centre();
      if (std::abs(c.x - x) > 0.5 || std::abs(c.y) > 4) continue;
      ++bars;
      EXPECT_NEAR(q.along(), 3.0, 0.01) << "zebra bars run along the road, 3 m";
      EXPECT_NEAR(q.across(), 0.5, 0.01);
      lo = std::min(lo, c.y);
      hi = std::max(hi, c.y);
    }
    EXPECT_EQ(bars, 6) << "at x=" << x;
    EXPECT_GT(hi - lo, 4.5) << "the bars span the 6 m road at x=" << x;
  }
  EXPECT_EQ(s.mesh.stats.crossings, 4u);
  // No dashes of the centre line run through the zebra at x=50.
  for (const auto& q : quads) {
    const glm::dvec2 c = q.centre();
    if (std::abs(c.y) < 0.2 && q.across() < 0.2) {
      EXPECT_GT(std::abs(c.x - 50), 2.0) << c.x;
    }
  }
}

TEST(GroundLayers, CrossingOnADiagonalRoadIsOrientedAcrossIt) {
  const Scene s = build("streets_crossings.osm");
  const glm::dvec2 dir(std::cos(kPi / 6), std::sin(kPi / 6));
  const glm::dvec2 node = glm::dvec2(0, 100) + dir * 50.0;
  int bars = 0;
  double lo = 1e9, hi = -1e9;
  for (const auto& q : markingQuads(s.mesh)) {
    const glm::dvec2 d = q.centre() - node;
    if (glm::length(d) > 4.5 || q.along() < 2.9) continue;
    ++bars;
    EXPECT_GT(std::abs(glm::dot(q.longAxis(), dir)), 0.999) << "bars parallel to the road";
    EXPECT_NEAR(glm::dot(d, dir), 0.0, 0.05) << "centred on the node along the road";
    const double across = glm::dot(d, glm::dvec2(-dir.y, dir.x));
    lo = std::min(lo, across);
    hi = std::max(hi, across);
  }
  EXPECT_EQ(bars, 6);  // 2 x 3.25 m tertiary: 6 bars of 0.5 m with 0.5 m gaps
  EXPECT_GT(hi - lo, 4.5);
}

TEST(GroundLayers, StopLinesBeforeSignalsPerDirection) {
  const Scene s = build("streets_crossings.osm");
  std::vector<Quad> stops;
  for (const auto& q : markingQuads(s.mesh)) {
    if (std::abs(q.centre().y) < 10 && q.along() < 0.6 && q.across() > 2.0) stops.push_back(q);
  }
  auto near = [&](double x, double y_sign) {
    for (const auto& q : stops) {
      const glm::dvec2 c = q.centre();
      if (std::abs(c.x - x) < 0.3 && c.y * y_sign > 1.0 && std::abs(c.y) < 2.0) return true;
    }
    return false;
  };
  // traffic_signals:direction=forward at x=120: eastbound traffic only, on its right (south).
  EXPECT_TRUE(near(117, -1));
  EXPECT_FALSE(near(123, +1));
  EXPECT_FALSE(near(117, +1));
  // Both directions at x=170: eastbound lanes before it, westbound lanes after it.
  EXPECT_TRUE(near(167, -1));
  EXPECT_TRUE(near(173, +1));
  EXPECT_EQ(stops.size(), 3u);
  for (const auto& q : stops) {
    EXPECT_NEAR(q.along(), 0.5, 0.01);
    EXPECT_NEAR(q.across(), 2.8, 0.01) << "across the approaching lanes";
  }
  // The oneway diagonal road: one stop line across both lanes, 3 m before its signals.
  const glm::dvec2 dir(std::cos(kPi / 6), std::sin(kPi / 6));
  const glm::dvec2 expected = glm::dvec2(0, 100) + dir * 77.0;
  int diagonal = 0;
  for (const auto& q : markingQuads(s.mesh)) {
    if (glm::length(q.centre() - expected) < 0.3 && q.along() < 0.6) {
      ++diagonal;
      EXPECT_NEAR(q.across(), 6.5 - 0.2, 0.01);
      EXPECT_GT(std::abs(glm::dot(glm::normalize(glm::dvec2(q.corners[1] - q.corners[0])), dir)),
                0.999);
    }
  }
  EXPECT_EQ(diagonal, 1);
}

TEST(GroundLayers, PathsNeverOverlapRoads) {
  const Scene s = build("streets_crossings.osm");
  const GroundDraw* road = drawOf(s.mesh, GroundLayer::Roads, GroundMaterial::Asphalt);
  const GroundDraw* footway = drawOf(s.mesh, GroundLayer::Paths, GroundMaterial::Footway);
  ASSERT_NE(road, nullptr);
  ASSERT_NE(footway, nullptr);
  EXPECT_LT(intersectionArea(trianglesOf(s.mesh, *road), trianglesOf(s.mesh, *footway)), 0.01);
  EXPECT_GT(footway->area_m2, 2 * 2 * 8.0) << "the footway parts beside the road remain";
}

TEST(GroundLayers, SidewalksBesideTheRoadInTheirOwnMaterial) {
  const Scene s = build("streets_rules.osm");
  const GroundDraw* sett = drawOf(s.mesh, GroundLayer::Roads, GroundMaterial::Sett);
  const GroundDraw* sidewalk = drawOf(s.mesh, GroundLayer::Paths, GroundMaterial::Sidewalk);
  ASSERT_NE(sett, nullptr);
  ASSERT_NE(sidewalk, nullptr);
  EXPECT_NEAR(sett->area_m2, 60 * 6 + kPi * 9, 2.0) << "Marktgasse, surface=sett";
  // Way 110 (both sides, 60 m x 2 m, round ends) and way 180 (left only, 60 m x 2 m).
  EXPECT_NEAR(sidewalk->area_m2, 3 * (120 + kPi), 3.0);
  EXPECT_LT(intersectionArea(trianglesOf(s.mesh, *sett), trianglesOf(s.mesh, *sidewalk)), 0.01);
}

TEST(GroundLayers, BridgeRaisedByLayerTunnelSkipped) {
  const Scene s = build("streets_bridge.osm");
  EXPECT_EQ(s.mesh.stats.tunnels_skipped, 1u);
  EXPECT_EQ(s.mesh.stats.bridges, 2u);
  EXPECT_EQ(s.mesh.stats.pillars, 6u) << "20 m spacing: 2 under the road, 4 under the footbridge";
  const GroundDraw* road = drawOf(s.mesh, GroundLayer::Roads, GroundMaterial::Asphalt);
  ASSERT_NE(road, nullptr);
  double deck_min = 1e9, deck_max = -1e9;
  for (const auto& t : trianglesOf(s.mesh, *road)) {
    for (const auto& p : t) {
      EXPECT_GT(p.y, -90.0) << "nothing of the tunnel at y=-100";
      if (p.y > 50) continue;
      if (p.x < 45 || p.x > 115) {
        EXPECT_NEAR(p.z, kRoadLayerZ, 1e-4) << p.x;
      }
      if (p.x > 70 && p.x < 90) {
        deck_min = std::min(deck_min, p.z);
        deck_max = std::max(deck_max, p.z);
      }
      if (std::abs(p.x - 50) < 0.01 && std::abs(p.y) < 2.9) {
        EXPECT_NEAR(p.z, kRoadLayerZ, 1e-3) << "the ramp starts at ground level";
      }
    }
  }
  EXPECT_NEAR(deck_min, 5.0 + kRoadLayerZ, 1e-3) << "layer 1: 5 m over the span";
  EXPECT_NEAR(deck_max, 5.0 + kRoadLayerZ, 1e-3);
  const GroundDraw* footway = drawOf(s.mesh, GroundLayer::Paths, GroundMaterial::Footway);
  ASSERT_NE(footway, nullptr);
  double foot_max = -1e9;
  for (const auto& t : trianglesOf(s.mesh, *footway)) {
    for (const auto& p : t) foot_max = std::max(foot_max, static_cast<double>(p.z));
  }
  EXPECT_NEAR(foot_max, 10.0 + kPathLayerZ, 1e-3) << "layer 2: 10 m";
  const GroundDraw* structure =
      drawOf(s.mesh, GroundLayer::Structures, GroundMaterial::BridgeStructure);
  ASSERT_NE(structure, nullptr);
  EXPECT_GT(structure->index_count, 0u);
  // Markings follow the deck.
  bool raised_marking = false;
  for (const auto& q : markingQuads(s.mesh)) {
    if (q.centre().x > 70 && q.centre().x < 90 && std::abs(q.centre().y) < 1) {
      EXPECT_NEAR(q.corners[0].z, 5.0 + kMarkingLayerZ, 1e-3);
      raised_marking = true;
    }
  }
  EXPECT_TRUE(raised_marking);
}

TEST(GroundLayers, ParkWithHoleForestAndWater) {
  const Scene s = build("streets_areas.osm");
  const GroundDraw* park = drawOf(s.mesh, GroundLayer::Areas, GroundMaterial::Park);
  ASSERT_NE(park, nullptr);
  EXPECT_EQ(park->polygon_count, 1u);
  EXPECT_NEAR(park->area_m2, 100 * 100 - 40 * 40, 5.0);
  expectNoOverlapAndExactArea(s.mesh, *park);
  for (const auto& t : trianglesOf(s.mesh, *park)) {
    const glm::dvec3 c = (t[0] + t[1] + t[2]) / 3.0;
    EXPECT_FALSE(c.x > 30.5 && c.x < 69.5 && c.y > 30.5 && c.y < 69.5) << "inside the hole";
  }
  const GroundDraw* forest = drawOf(s.mesh, GroundLayer::Areas, GroundMaterial::Forest);
  ASSERT_NE(forest, nullptr);
  EXPECT_NEAR(forest->area_m2, 5000, 3.0);
  // Water: the pond, the river (200 m x 20 m) and the stream (100 m x 2.5 m), round ends.
  const GroundDraw* water = drawOf(s.mesh, GroundLayer::Water, GroundMaterial::Water);
  ASSERT_NE(water, nullptr);
  const double expected = 1200 + 200 * 20 + kPi * 100 + 100 * 2.5 + kPi * 1.5625;
  EXPECT_NEAR(water->area_m2, expected, expected * 0.005);
  // Three water bodies; the scene is wider than a 256 m work tile, whose border at x = 206 m
  // cuts the pond and the river into two pieces each.
  EXPECT_EQ(water->polygon_count, 5u);
  EXPECT_NE(drawOf(s.mesh, GroundLayer::Areas, GroundMaterial::Parking), nullptr);
  EXPECT_NE(drawOf(s.mesh, GroundLayer::Paths, GroundMaterial::Pedestrian), nullptr);
  EXPECT_NEAR(drawOf(s.mesh, GroundLayer::Areas, GroundMaterial::Residential)->area_m2,
              550.0 * 550.0, 20.0);
  // Layer heights: park above residential by its priority, water above all areas.
  auto zOf = [&](const GroundDraw* d) {
    return s.mesh.vertices[s.mesh.indices[d->first_index]].position.z;
  };
  EXPECT_NEAR(zOf(park), groundLayerZ(GroundLayer::Areas, GroundMaterial::Park), 1e-6);
  EXPECT_GT(zOf(park), zOf(drawOf(s.mesh, GroundLayer::Areas, GroundMaterial::Residential)));
  EXPECT_NEAR(zOf(water), kWaterLayerZ, 1e-6);
  EXPECT_EQ(s.mesh.stats.areas, 7u);
  EXPECT_EQ(s.mesh.stats.waterways, 2u);
}

TEST(GroundLayers, MeshContract) {
  const Scene s = build("streets_crossings.osm");
  ASSERT_FALSE(s.mesh.draws.empty());
  for (std::size_t i = 1; i < s.mesh.draws.size(); ++i) {
    const auto& a = s.mesh.draws[i - 1];
    const auto& b = s.mesh.draws[i];
    EXPECT_TRUE(a.layer < b.layer || (a.layer == b.layer && a.material < b.material));
    EXPECT_EQ(a.first_index + a.index_count, b.first_index);
  }
  for (uint32_t index : s.mesh.indices) ASSERT_LT(index, s.mesh.vertices.size());
  for (const auto& v : s.mesh.vertices) {
    EXPECT_EQ(v.building, kNoBuilding);
    EXPECT_EQ(v.facade_uv, glm::vec2(-1.0f));
    EXPECT_NEAR(v.normal.z, 1.0f, 1e-5f) << "flat ground: normals up";
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(v.position[k], s.mesh.bounds_min[k]);
      EXPECT_LE(v.position[k], s.mesh.bounds_max[k]);
    }
  }
  EXPECT_EQ(groundMaterialColour(GroundMaterial::Asphalt),
            s.mesh
                .vertices[s.mesh.indices[drawOf(s.mesh, GroundLayer::Roads, GroundMaterial::Asphalt)
                                             ->first_index]]
                .colour);
}

TEST(GroundLayers, DrapesOnTheGroundHeightFunction) {
  GroundLayerOptions options;
  options.ground_height = [](double x, double y) { return 100.0 + 0.1 * x + 0.05 * y; };
  options.drape_cell_m = 10.0;
  const Scene s = build("streets_t_junction.osm", options);
  const GroundDraw* road = drawOf(s.mesh, GroundLayer::Roads, GroundMaterial::Asphalt);
  ASSERT_NE(road, nullptr);
  const glm::dvec3 slope_normal = glm::normalize(glm::dvec3(-0.1, -0.05, 1.0));
  for (const auto& t : trianglesOf(s.mesh, *road)) {
    double lo_x = 1e9, hi_x = -1e9, lo_y = 1e9, hi_y = -1e9;
    for (const auto& p : t) {
      EXPECT_NEAR(p.z, options.ground_height(p.x, p.y) + kRoadLayerZ, 2e-3);
      lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x);
      lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
    }
    EXPECT_LE(hi_x - lo_x, 10.0 + 1e-3) << "cut into 10 m cells";
    EXPECT_LE(hi_y - lo_y, 10.0 + 1e-3);
  }
  const auto& v = s.mesh.vertices[s.mesh.indices[road->first_index]];
  EXPECT_NEAR(glm::dot(glm::dvec3(v.normal), slope_normal), 1.0, 1e-5);
  expectNoOverlapAndExactArea(s.mesh, *road);
  for (const auto& q : markingQuads(s.mesh)) {
    for (const auto& p : q.corners) {
      EXPECT_NEAR(p.z, options.ground_height(p.x, p.y) + kMarkingLayerZ, 0.02);
    }
  }
}

TEST(GroundLayers, BadRecordsWarnAndAreLeftOut) {
  OsmImportResult osm;
  osm.street_nodes.resize(3);
  osm.street_nodes[0].position = {0, 0};
  osm.street_nodes[1].position = {50, 0};
  osm.street_nodes[2].position = {std::numeric_limits<double>::quiet_NaN(), 0};
  StreetWay good;
  good.osm_id = 1;
  good.road_class = RoadClass::Residential;
  good.width_m = 6;
  good.nodes = {0, 1};
  StreetWay out_of_range = good, zero_width = good, not_a_number = good, single = good;
  out_of_range.osm_id = 2;
  out_of_range.nodes = {0, 7};
  zero_width.osm_id = 3;
  zero_width.width_m = 0;
  not_a_number.osm_id = 4;
  not_a_number.nodes = {0, 2};
  single.osm_id = 5;
  single.nodes = {1};
  StreetWay far = good;  // a node 3000 km away: a broken coordinate
  far.osm_id = 8;
  far.nodes = {0, 3};
  osm.street_nodes.push_back({});
  osm.street_nodes[3].position = {3.0e6, 0};
  osm.streets = {good, out_of_range, zero_width, not_a_number, single, far};
  AreaRecord line_area;
  line_area.osm_id = 6;
  line_area.polygons.push_back({{{0, 0}, {1, 1}}, {}});
  AreaRecord huge;  // 2000 km square
  huge.osm_id = 9;
  huge.polygons.push_back({{{0, 0}, {2e6, 0}, {2e6, 2e6}, {0, 2e6}}, {}});
  osm.areas = {line_area, huge};
  WaterwayRecord dot;
  dot.osm_id = 7;
  dot.points = {{3, 3}};
  dot.width_m = 5;
  osm.waterways = {dot};

  Diagnostics diagnostics;
  GroundMesh mesh;
  GroundLayerOptions draped;
  draped.ground_height = [](double x, double y) { return 0.0; };
  ASSERT_NO_THROW(mesh = buildGroundLayers(osm, diagnostics, draped));
  for (const char* where :
       {"way 2", "way 3", "way 4", "way 5", "way 6", "way 7", "way 8", "way 9"}) {
    bool found = false;
    for (const auto& d : diagnostics.all())
      found |= d.kind == "ground-geometry" && d.where == where;
    EXPECT_TRUE(found) << where;
  }
  EXPECT_EQ(mesh.stats.roads, 1u);
  const GroundDraw* road = drawOf(mesh, GroundLayer::Roads, GroundMaterial::Asphalt);
  ASSERT_NE(road, nullptr);
  EXPECT_NEAR(road->area_m2, 300 + kPi * 9, 1.0);
  EXPECT_LT(mesh.stats.total_seconds, 1.0) << "broken coordinates must not blow up the tiles";
}

}  // namespace
}  // namespace polis
