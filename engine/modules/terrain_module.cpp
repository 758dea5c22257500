#include "engine/modules/terrain_module.hpp"

#include "engine/modules/static_mesh_module.hpp"

namespace polis {

std::unique_ptr<RenderModule> createTerrainModule(GpuContext& gpu,
                                                  const std::vector<TerrainChunk>& chunks) {
  std::size_t vertex_count = 0, index_count = 0;
  for (const TerrainChunk& chunk : chunks) {
    vertex_count += chunk.vertices.size();
    index_count += chunk.indices.size();
  }
  std::vector<CityVertex> vertices;
  std::vector<uint32_t> indices;
  vertices.reserve(vertex_count);
  indices.reserve(index_count);
  for (const TerrainChunk& chunk : chunks) {
    const auto base = static_cast<uint32_t>(vertices.size());
    vertices.insert(vertices.end(), chunk.vertices.begin(), chunk.vertices.end());
    for (uint32_t i : chunk.indices) indices.push_back(base + i);
  }
  return createStaticMeshModule(gpu, "terrain", "mesh.frag", vertices, indices);
}

}  // namespace polis
