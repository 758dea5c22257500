// Ground layers cut along the terrain mesh: every piece lies in one terrain triangle at its
// layer's offset, shaded with the terrain's normals; sea-level terrain painted as water.
#include "city/terrain_drape.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

namespace polis {
namespace {

double hills(double x, double y) { return 12.0 * std::sin(x / 37.0) * std::cos(y / 23.0) + 4.0; }

Terrain hillTerrain() {
  TerrainOptions options;
  options.spacing_m = 16;
  return Terrain(hills, 16.0, LocalBounds{{-256, -256}, {256, 256}}, options);
}

// One triangle and one quad of a layer, corners draped like buildGroundLayers does it.
GroundMesh sampleMesh(const Terrain& terrain, double offset) {
  GroundMesh mesh;
  auto vertex = [&](double x, double y) {
    CityVertex v{};
    v.position = glm::vec3(x, y, terrain.surfaceHeightAt(x, y) + offset);
    v.normal = glm::vec3(0, 0, 1);
    v.colour = glm::vec3(0.1f, 0.2f, 0.3f);
    v.facade_uv = glm::vec2(-1);
    v.building = kNoBuilding;
    return v;
  };
  mesh.vertices = {vertex(-70, -50), vertex(95, -31), vertex(12, 88), vertex(-3, -7),
                   vertex(41, -7), vertex(41, 30)};
  mesh.indices = {0, 1, 2, 3, 4, 5};
  mesh.draws.push_back({GroundLayer::Roads, GroundMaterial::Asphalt, 0, 3, 1, 0});
  mesh.draws.push_back({GroundLayer::Markings, GroundMaterial::MarkingWhite, 3, 3, 0, 0});
  return mesh;
}

double area(const GroundMesh& mesh, const GroundDraw& draw) {
  double sum = 0;
  for (uint32_t t = draw.first_index; t < draw.first_index + draw.index_count; t += 3) {
    const glm::dvec3 a = mesh.vertices[mesh.indices[t]].position;
    const glm::dvec3 b = mesh.vertices[mesh.indices[t + 1]].position;
    const glm::dvec3 c = mesh.vertices[mesh.indices[t + 2]].position;
    sum += 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  }
  return sum;
}

TEST(TerrainDrape, PiecesLieInOneTerrainTriangleAtTheLayerOffset) {
  const Terrain terrain = hillTerrain();
  const double offset = 0.03;
  GroundMesh mesh = sampleMesh(terrain, offset);
  const GroundMesh before = mesh;
  conformGroundToTerrain(mesh, terrain);
  ASSERT_EQ(mesh.draws.size(), 2u);
  EXPECT_GT(mesh.draws[0].index_count, 60u) << "a 150 m triangle crosses many 16 m cells";
  EXPECT_EQ(mesh.draws[1].first_index, mesh.draws[0].index_count);
  for (int d = 0; d < 2; ++d) {
    const GroundDraw& draw = mesh.draws[d];
    EXPECT_NEAR(area(mesh, draw), area(before, before.draws[d]), 1e-3);
    for (uint32_t t = draw.first_index; t < draw.first_index + draw.index_count; t += 3) {
      glm::dvec3 corner[3];
      for (int k = 0; k < 3; ++k) corner[k] = mesh.vertices[mesh.indices[t + k]].position;
      const glm::dvec3 a = corner[0], b = corner[1], c = corner[2];
      ASSERT_GT((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x), 0.0) << "counter-clockwise";
      // Inside one terrain triangle the drawn surface is this triangle's plane minus the
      // offset: check it at the corners, the centroid and the edge midpoints.
      for (const glm::dvec3& p : {a, b, c, (a + b + c) / 3.0, (a + b) / 2.0, (b + c) / 2.0}) {
        ASSERT_NEAR(p.z - terrain.surfaceHeightAt(p.x, p.y), offset, 2e-4)
            << "at " << p.x << ", " << p.y;
      }
    }
  }
  // Shading: the terrain's smooth vertex normals, not the flat ones the layer came with.
  double tilted = 0;
  for (const CityVertex& v : mesh.vertices) {
    EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
    EXPECT_EQ(v.colour, glm::vec3(0.1f, 0.2f, 0.3f));
    tilted = std::max<double>(tilted, 1.0 - v.normal.z);
  }
  EXPECT_GT(tilted, 0.01);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(mesh.bounds_min[k], mesh.bounds_max[k]);
  }
}

TEST(TerrainDrape, RaisedTrianglesAndStructuresStayAsBuilt) {
  const Terrain terrain = hillTerrain();
  GroundMesh mesh = sampleMesh(terrain, 5.0);  // a bridge deck 5 m up
  mesh.draws[1].layer = GroundLayer::Structures;
  const GroundMesh before = mesh;
  conformGroundToTerrain(mesh, terrain);
  ASSERT_EQ(mesh.indices.size(), before.indices.size());
  for (std::size_t i = 0; i < mesh.indices.size(); ++i)
    EXPECT_EQ(mesh.vertices[mesh.indices[i]].position,
              before.vertices[before.indices[i]].position);
}

TEST(TerrainDrape, FlatTerrainChangesNothing) {
  const Terrain flat = Terrain::flat(LocalBounds{{-256, -256}, {256, 256}});
  GroundMesh mesh = sampleMesh(flat, 0.03);
  const std::size_t indices = mesh.indices.size();
  conformGroundToTerrain(mesh, flat);
  EXPECT_EQ(mesh.indices.size(), indices);
}

TEST(TerrainDrape, SeaLevelTerrainIsPaintedAsWater) {
  TerrainOptions options;
  options.spacing_m = 16;
  // A coast: sea (-20 m, the origin lies 20 m above the sea) west of x = 0, a slope east.
  const Terrain terrain([](double x, double) { return x < 0 ? -20.0 : -20.0 + 0.2 * x; }, 16.0,
                        LocalBounds{{-128, -64}, {128, 64}}, options);
  std::vector<TerrainChunk> chunks = terrain.buildChunks();
  const glm::vec3 water(0.05f, 0.13f, 0.27f);
  paintSea(chunks, -20.0 + 0.5, water);
  std::size_t sea = 0, land = 0;
  for (const TerrainChunk& chunk : chunks) {
    for (const CityVertex& v : chunk.vertices) {
      if (v.position.x <= 0) {
        EXPECT_EQ(v.colour, water);
        EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
        ++sea;
      } else {
        EXPECT_NE(v.colour, water);
        ++land;
      }
    }
  }
  EXPECT_GT(sea, 0u);
  EXPECT_GT(land, 0u);
}

}  // namespace
}  // namespace polis
