// Distance levels built with meshoptimizer: fewer triangles per level, indices valid, level 0
// untouched, degenerate input handled.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "engine/mesh_lod.hpp"

namespace polis {
namespace {

// A UV sphere with per-face vertices (like the tree models: flat normals split every edge).
void facetedSphere(int rings, int segments, std::vector<MeshVertex>& vertices,
                   std::vector<uint32_t>& indices) {
  auto point = [&](int r, int s) {
    const double theta = M_PI * r / rings, phi = 2 * M_PI * s / segments;
    return glm::vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                     1 + std::cos(theta));
  };
  auto triangle = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    for (glm::vec3 p : {a, b, c}) {
      indices.push_back(static_cast<uint32_t>(vertices.size()));
      vertices.push_back({p, n, glm::vec3(0.2f, 0.5f, 0.1f), {-1, -1}, 0});
    }
  };
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const glm::vec3 a = point(r, s), b = point(r + 1, s), c = point(r + 1, s + 1), d = point(r, s + 1);
      if (r > 0) triangle(a, b, d);
      if (r < rings - 1) triangle(b, c, d);
    }
}

TEST(MeshLod, LevelsShrinkAndStayValid) {
  std::vector<MeshVertex> vertices;
  std::vector<uint32_t> indices;
  facetedSphere(16, 24, vertices, indices);
  const MeshLods lods = buildMeshLods(vertices, indices);
  ASSERT_EQ(lods.levels.size(), 3u);
  EXPECT_EQ(lods.levels[0].first_index, 0u);
  EXPECT_EQ(lods.levels[0].index_count, indices.size());
  EXPECT_TRUE(std::equal(indices.begin(), indices.end(), lods.indices.begin()));
  for (std::size_t l = 1; l < lods.levels.size(); ++l) {
    const MeshLodLevel& level = lods.levels[l];
    EXPECT_EQ(level.index_count % 3, 0u);
    EXPECT_GT(level.index_count, 0u);
    EXPECT_LT(level.index_count, lods.levels[l - 1].index_count) << "level " << l;
    ASSERT_LE(level.first_index + level.index_count, lods.indices.size());
    for (uint32_t i = 0; i < level.index_count; ++i)
      EXPECT_LT(lods.indices[level.first_index + i], vertices.size());
  }
  // Level 1 aims for 40 % of the triangles, level 2 for 15 %; the error bound stops it short
  // on this coarse sphere, whose seam stays open.
  EXPECT_LT(lods.levels[1].index_count, indices.size() * 0.95);
  EXPECT_LT(lods.levels[2].index_count, indices.size() * 0.6);
}

TEST(MeshLod, EmptyAndTinyMeshes) {
  EXPECT_TRUE(buildMeshLods({}, {}).levels.empty());
  std::vector<MeshVertex> vertices;
  std::vector<uint32_t> indices;
  facetedSphere(2, 3, vertices, indices);  // a handful of triangles
  const MeshLods lods = buildMeshLods(vertices, indices);
  ASSERT_EQ(lods.levels.size(), 3u);
  for (const MeshLodLevel& level : lods.levels) {
    EXPECT_GT(level.index_count, 0u);
    EXPECT_LE(level.index_count, indices.size());
  }
}

}  // namespace
}  // namespace polis
