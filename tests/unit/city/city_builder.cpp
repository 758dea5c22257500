// buildCity over several records: draws, bounds, stats, warnings for bad geometry.
#include "city/city_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "city/terrain.hpp"
#include "mesh_checks.hpp"

namespace polis {
namespace {

BuildingRecord square(int64_t id, glm::dvec2 at, double side) {
  BuildingRecord r;
  r.osm_id = id;
  r.building_type = "yes";
  r.polygons.push_back(
      {{at, at + glm::dvec2(side, 0), at + glm::dvec2(side, side), at + glm::dvec2(0, side)}, {}});
  return r;
}

TEST(BuildCity, DrawsCoverEachBuildingsIndices) {
  std::vector<BuildingRecord> records;
  records.push_back(square(1, {0, 0}, 10));
  records.back().height_m = 12;
  records.push_back(square(2, {50, 0}, 8));
  records.back().roof_shape = "hipped";
  records.back().levels = 2;
  records.push_back(square(3, {-40, 30}, 12));
  records.back().roof_shape = "gabled";
  records.back().osm_type = OsmType::Relation;
  records.back().is_part = true;

  Diagnostics diagnostics;
  CityBuildStats stats;
  const CityMesh mesh = buildCity(records, "test.osm", diagnostics, &stats);
  EXPECT_EQ(diagnostics.count(), 0u);
  ASSERT_EQ(mesh.buildings.size(), 3u);
  EXPECT_EQ(stats.buildings, 3u);
  EXPECT_EQ(stats.skipped, 0u);
  EXPECT_EQ(stats.roofs_by_shape[static_cast<int>(RoofShape::Flat)], 1u);
  EXPECT_EQ(stats.roofs_by_shape[static_cast<int>(RoofShape::Hipped)], 1u);
  EXPECT_EQ(stats.roofs_by_shape[static_cast<int>(RoofShape::Gabled)], 1u);
  EXPECT_EQ(mesh.facades.size(), 12u);

  uint32_t next = 0;
  const CityMesh solid = withWallTriangles(mesh);
  for (uint32_t b = 0; b < mesh.buildings.size(); ++b) {
    const BuildingDraw& draw = mesh.buildings[b];
    EXPECT_EQ(draw.first_index, next);
    next += draw.index_count;
    const auto report = test::checkBuilding(solid, b);
    EXPECT_EQ(report.open_edges, 0u) << "building " << b;
    EXPECT_EQ(report.inverted, 0u) << "building " << b;
    for (uint32_t i = draw.first_index; i < draw.first_index + draw.index_count; ++i) {
      const CityVertex& v = mesh.vertices[mesh.indices[i]];
      EXPECT_EQ(v.building, b);
      for (int k = 0; k < 3; ++k) {
        EXPECT_GE(v.position[k], draw.bounds_min[k]);
        EXPECT_LE(v.position[k], draw.bounds_max[k]);
      }
    }
  }
  EXPECT_EQ(next, mesh.indices.size());
  EXPECT_EQ(mesh.buildings[0].osm_id, 1);
  EXPECT_EQ(mesh.buildings[2].osm_type, OsmType::Relation);
  EXPECT_TRUE(mesh.buildings[2].is_part);
  EXPECT_FLOAT_EQ(mesh.buildings[0].bounds_max.z, 12.0f);
  EXPECT_FLOAT_EQ(mesh.bounds_min.x, -40.0f);
  EXPECT_FLOAT_EQ(mesh.bounds_max.x, 58.0f);
  EXPECT_FLOAT_EQ(mesh.bounds_max.z, 12.0f);
  for (const FacadeFrame& f : mesh.facades) EXPECT_LT(f.building, 3u);
}

TEST(BuildCity, BadGeometryIsSkippedWithAWarningNamingTheElement) {
  std::vector<BuildingRecord> records;
  BuildingRecord bowtie;
  bowtie.osm_id = 99;
  bowtie.polygons.push_back({{{0, 0}, {10, 10}, {10, 0}, {0, 10}}, {}});
  records.push_back(bowtie);
  BuildingRecord sliver;
  sliver.osm_id = 100;
  sliver.polygons.push_back({{{0, 0}, {10, 0}, {20, 0}}, {}});
  records.push_back(sliver);
  BuildingRecord empty;
  empty.osm_id = 101;
  records.push_back(empty);
  records.push_back(square(5, {100, 100}, 6));

  Diagnostics diagnostics;
  CityBuildStats stats;
  const CityMesh mesh = buildCity(records, "bad.osm", diagnostics, &stats);
  EXPECT_EQ(stats.buildings, 1u);
  EXPECT_EQ(stats.skipped, 3u);
  ASSERT_EQ(mesh.buildings.size(), 1u);
  EXPECT_EQ(mesh.buildings[0].osm_id, 5);
  EXPECT_EQ(diagnostics.count("bad-geometry"), 3u);
  bool named = false;
  for (const auto& d : diagnostics.all()) named = named || d.where == "bad.osm way 99";
  EXPECT_TRUE(named);
  for (const CityVertex& v : mesh.vertices) EXPECT_EQ(v.building, 0u);
}

TEST(BuildCity, RepairsDuplicateNodesAndKeepsTheBuilding) {
  BuildingRecord r = square(7, {0, 0}, 10);
  Ring& ring = r.polygons[0].outer;
  ring.insert(ring.begin() + 1, ring[0]);  // node drawn twice
  ring.insert(ring.begin() + 3, {10, 5});  // node in the middle of a wall
  ring.push_back(ring[0]);                 // repeated closing node
  Diagnostics diagnostics;
  CityBuildStats stats;
  const CityMesh mesh = buildCity({r}, "dup.osm", diagnostics, &stats);
  EXPECT_EQ(stats.buildings, 1u);
  EXPECT_EQ(mesh.facades.size(), 4u);  // the collinear node does not split a wall
  EXPECT_EQ(test::checkMesh(mesh).open_edges, 0u);
}

TEST(BuildCity, MultipolygonWithSeveralOuterRings) {
  BuildingRecord r = square(8, {0, 0}, 10);
  r.osm_type = OsmType::Relation;
  r.roof_shape = "pyramidal";
  r.polygons.push_back(square(0, {20, 0}, 10).polygons[0]);
  r.polygons[1].holes.push_back({{23, 3}, {23, 7}, {27, 7}, {27, 3}});
  Diagnostics diagnostics;
  CityBuildStats stats;
  const CityMesh mesh = buildCity({r}, "multi.osm", diagnostics, &stats);
  ASSERT_EQ(mesh.buildings.size(), 1u);
  EXPECT_EQ(mesh.facades.size(), 12u);
  const auto report = test::checkMesh(mesh);
  EXPECT_EQ(report.open_edges, 0u);
  EXPECT_EQ(report.inverted, 0u);
  EXPECT_EQ(stats.roof_fallbacks, 0u);  // the courtyard part gets a skeleton pyramid
}

TEST(BuildCity, UnknownShapesAreCounted) {
  BuildingRecord r = square(9, {0, 0}, 10);
  r.roof_shape = "many";
  Diagnostics diagnostics;
  CityBuildStats stats;
  buildCity({r}, "u.osm", diagnostics, &stats);
  EXPECT_EQ(stats.unknown_roof_shapes, 1u);
  EXPECT_EQ(stats.roofs_by_shape[static_cast<int>(RoofShape::Flat)], 1u);
  EXPECT_EQ(diagnostics.count("unknown-roof-shape"), 1u);
}

TEST(BuildCity, HolesInDomesFallBackToFlatWithAWarning) {
  BuildingRecord r = square(10, {0, 0}, 20);
  r.roof_shape = "dome";
  r.polygons[0].holes.push_back({{5, 5}, {5, 15}, {15, 15}, {15, 5}});
  Diagnostics diagnostics;
  CityBuildStats stats;
  const CityMesh mesh = buildCity({r}, "dome.osm", diagnostics, &stats);
  EXPECT_EQ(stats.roof_fallbacks, 1u);
  ASSERT_EQ(diagnostics.count("roof-fallback"), 1u);
  EXPECT_EQ(diagnostics.all()[0].where, "dome.osm way 10");
  const auto report = test::checkMesh(mesh);
  EXPECT_EQ(report.open_edges, 0u);
  EXPECT_NEAR(report.max_z, mesh.buildings[0].bounds_max.z, 1e-6);
}

TEST(BuildCity, ManyBuildingsStayConsistent) {
  std::vector<BuildingRecord> records;
  const char* shapes[] = {"", "gabled", "hipped", "skillion", "dome", "mansard", "round"};
  for (int i = 0; i < 700; ++i) {
    records.push_back(square(i, {(i % 30) * 25.0, (i / 30) * 25.0}, 8 + i % 7));
    records.back().roof_shape = shapes[i % 7];
  }
  Diagnostics diagnostics;
  CityBuildStats stats;
  const CityMesh mesh = buildCity(records, "grid.osm", diagnostics, &stats);
  EXPECT_EQ(stats.buildings, 700u);
  EXPECT_EQ(stats.roof_fallbacks, 0u);
  EXPECT_EQ(diagnostics.count(), 0u);
  for (uint32_t idx : mesh.indices) ASSERT_LT(idx, mesh.vertices.size());
}

// A bowl with its lowest point at (48, 48), planar in each quadrant, so that the terrain mesh
// (8 m grid lines through the creases) reproduces it exactly.
double valley(double x, double y) {
  return (x < 48 ? 0.2 * (48 - x) : 0.3 * (x - 48)) + (y < 48 ? 0.1 * (48 - y) : 0.15 * (y - 48));
}

Terrain valleyTerrain() {
  TerrainOptions options;
  options.spacing_m = 8;
  return Terrain(valley, 8.0, LocalBounds{{-64, -64}, {192, 192}}, options);
}

double minZ(const CityMesh& mesh, const BuildingDraw& draw) {
  double lowest = 1e9;
  for (uint32_t i = draw.first_index; i < draw.first_index + draw.index_count; ++i)
    lowest = std::min<double>(lowest, mesh.vertices[mesh.indices[i]].position.z);
  return lowest;
}

TEST(BuildCity, BuildingsOnASlopeStandOnTheLowestGroundUnderThem) {
  const Terrain terrain = valleyTerrain();
  // One building on the western slope, one straddling the valley floor (its lowest ground is
  // inside the footprint, not at a corner), one with its footprint beginning uphill.
  std::vector<BuildingRecord> records{square(1, {10, 20}, 12), square(2, {40, 40}, 16),
                                      square(3, {100, 60}, 10)};
  for (auto& r : records) r.height_m = 9;
  Diagnostics diagnostics;
  const CityMesh flat = buildCity(records, "slope.osm", diagnostics);
  const CityMesh mesh = buildCity(records, "slope.osm", diagnostics, nullptr, &terrain);
  EXPECT_EQ(diagnostics.count(), 0u);
  ASSERT_EQ(mesh.buildings.size(), 3u);
  const double expected[] = {valley(22, 32), valley(48, 48), valley(100, 60)};
  for (uint32_t b = 0; b < 3; ++b) {
    const BuildingDraw& draw = mesh.buildings[b];
    const double base = terrain.minHeightUnder(records[b].polygons[0]);
    EXPECT_NEAR(base, expected[b], 1e-4) << "building " << b;
    // The walls reach down to the lowest ground; the whole building is raised by it.
    EXPECT_NEAR(minZ(mesh, draw), base, 1e-4) << "building " << b;
    EXPECT_NEAR(draw.bounds_max.z, base + 9.0, 1e-4) << "building " << b;
    // No corner of the footprint lies below the base: nothing floats downhill.
    for (const glm::dvec2& p : records[b].polygons[0].outer)
      EXPECT_GE(terrain.surfaceHeightAt(p.x, p.y), base - 1e-6);
    // Same shape as on flat ground, moved up by the base.
    const BuildingDraw& flat_draw = flat.buildings[b];
    ASSERT_EQ(draw.index_count, flat_draw.index_count);
    for (uint32_t i = 0; i < draw.index_count; ++i) {
      const glm::vec3 a = mesh.vertices[mesh.indices[draw.first_index + i]].position;
      const glm::vec3 f = flat.vertices[flat.indices[flat_draw.first_index + i]].position;
      ASSERT_NEAR(a.z - f.z, base, 1e-4);
      ASSERT_EQ(a.x, f.x);
    }
  }
  for (const FacadeFrame& f : mesh.facades) {
    EXPECT_NEAR(f.origin.z, minZ(mesh, mesh.buildings[f.building]), 1e-4);
    EXPECT_EQ(f.base_m, 0.0);  // still relative to the ground
  }
}

TEST(BuildCity, TouchingBuildingPartsShareOneBase) {
  const Terrain terrain = valleyTerrain();
  std::vector<BuildingRecord> records{square(1, {0, 0}, 10), square(2, {10, 0}, 10),
                                      square(3, {30, 0}, 10)};
  for (auto& r : records) r.is_part = true;
  records[2].is_part = false;  // a separate building beside them keeps its own base
  records[2].polygons[0] = square(3, {20.0, 0}, 10).polygons[0];
  const std::vector<double> bases = buildingBaseHeights(records, &terrain);
  ASSERT_EQ(bases.size(), 3u);
  EXPECT_NEAR(bases[0], valley(20, 10), 1e-5);  // the lower part's ground, not its own
  EXPECT_NEAR(bases[1], valley(20, 10), 1e-5);
  EXPECT_NEAR(bases[2], valley(30, 10), 1e-5);
  EXPECT_EQ(buildingBaseHeights(records, nullptr), std::vector<double>(3, 0.0));
  const Terrain flat = Terrain::flat(LocalBounds{{-64, -64}, {64, 64}});
  EXPECT_EQ(buildingBaseHeights(records, &flat), std::vector<double>(3, 0.0));
}

}  // namespace
}  // namespace polis
