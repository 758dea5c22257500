// buildCity over several records: draws, bounds, stats, warnings for bad geometry.
#include "city/city_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
  for (uint32_t b = 0; b < mesh.buildings.size(); ++b) {
    const BuildingDraw& draw = mesh.buildings[b];
    EXPECT_EQ(draw.first_index, next);
    next += draw.index_count;
    const auto report = test::checkMesh(mesh, draw.first_index, draw.index_count);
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

}  // namespace
}  // namespace polis
