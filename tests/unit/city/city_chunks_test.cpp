#include <gtest/gtest.h>

#include "city/city_builder.hpp"

namespace polis {
namespace {

BuildingRecord house(int64_t id, double x) {
  BuildingRecord r;
  r.osm_id = id;
  r.building_type = "house";
  r.roof_shape = id % 2 ? "gabled" : "hipped";
  r.polygons.push_back({{{x, 0}, {x + 8, 0}, {x + 8, 12}, {x, 12}}, {}});
  return r;
}

// The chunk sink sees every vertex and index exactly once, in order, in whole buildings.
TEST(CityChunks, RangesTileTheMeshInWholeBuildings) {
  std::vector<BuildingRecord> records;
  for (int i = 0; i < 11; ++i) records.push_back(house(i + 1, i * 20.0));
  Diagnostics diagnostics;
  std::vector<CityMeshRange> ranges;
  const CityMesh mesh = buildCity(records, "test", diagnostics, nullptr, nullptr,
                                  [&](const CityMesh&, const CityMeshRange& r) { ranges.push_back(r); }, 3);
  ASSERT_EQ(ranges.size(), 4u);  // 3 + 3 + 3 + 2 buildings
  std::size_t next_vertex = 0, next_index = 0, next_facade = 0;
  for (const auto& r : ranges) {
    EXPECT_EQ(r.first_vertex, next_vertex);
    EXPECT_EQ(r.first_index, next_index);
    EXPECT_EQ(r.first_facade, next_facade);
    for (std::size_t f = r.first_facade; f < r.first_facade + r.facade_count; ++f)
      EXPECT_EQ(mesh.facades[f].building, mesh.facades[r.first_facade].building + (f - r.first_facade) / 4)
          << "walls of whole buildings, in building order";
    next_facade += r.facade_count;
    for (std::size_t i = r.first_index; i < r.first_index + r.index_count; ++i) {
      EXPECT_GE(mesh.indices[i], r.first_vertex);
      EXPECT_LT(mesh.indices[i], r.first_vertex + r.vertex_count);
    }
    next_vertex += r.vertex_count;
    next_index += r.index_count;
  }
  EXPECT_EQ(next_vertex, mesh.vertices.size());
  EXPECT_EQ(next_index, mesh.indices.size());
  EXPECT_EQ(next_facade, mesh.facades.size());
}

}  // namespace
}  // namespace polis
