#include "engine/mesh_lod.hpp"

#include <meshoptimizer.h>

#include <algorithm>

namespace polis {

MeshLods buildMeshLods(std::span<const MeshVertex> vertices, std::span<const uint32_t> indices,
                       const MeshLodOptions& options) {
  MeshLods lods;
  if (vertices.empty() || indices.size() < 3) return lods;
  lods.indices.assign(indices.begin(), indices.end());
  lods.levels.push_back({0, static_cast<uint32_t>(indices.size())});

  // Per-face attributes split vertices along every edge; simplification needs them welded.
  std::vector<uint32_t> welded(indices.size());
  meshopt_generateShadowIndexBuffer(welded.data(), indices.data(), indices.size(),
                                    &vertices[0].position, vertices.size(), sizeof(glm::vec3),
                                    sizeof(MeshVertex));
  std::vector<uint32_t> previous = welded;
  for (std::size_t level = 0; level < options.triangle_ratio.size(); ++level) {
    const std::size_t target =
        std::max<std::size_t>(3, std::size_t(indices.size() * options.triangle_ratio[level]) / 3 * 3);
    std::vector<uint32_t> simplified(previous.size());
    float error = 0;
    std::size_t count = meshopt_simplify(simplified.data(), previous.data(), previous.size(),
                                         &vertices[0].position.x, vertices.size(),
                                         sizeof(MeshVertex), target, options.max_error[level], 0,
                                         &error);
    if (count > target * 3 / 2) {
      count = meshopt_simplifySloppy(simplified.data(), previous.data(), previous.size(),
                                     &vertices[0].position.x, vertices.size(), sizeof(MeshVertex),
                                     target, options.max_error[level], &error);
    }
    // Sloppy simplification can collapse a small mesh to nothing: keep the previous level.
    if (count == 0 || count > previous.size()) count = previous.size(), simplified = previous;
    simplified.resize(count);
    lods.levels.push_back({static_cast<uint32_t>(lods.indices.size()), static_cast<uint32_t>(count)});
    lods.indices.insert(lods.indices.end(), simplified.begin(), simplified.end());
    previous = std::move(simplified);
  }
  return lods;
}

}  // namespace polis
