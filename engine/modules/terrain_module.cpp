#include "engine/modules/terrain_module.hpp"

#include "engine/device.hpp"
#include "engine/modules/mesh_buffers.hpp"

namespace polis {
namespace {

class TerrainModule final : public RenderModule {
 public:
  TerrainModule(GpuContext& gpu, const std::vector<TerrainChunk>& chunks)
      : gpu_(gpu), pipelines_(createCityVertexPipelines(gpu, "mesh.frag")) {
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
    mesh_ = uploadMesh(gpu, vertices, indices);
  }

  ~TerrainModule() override {
    destroyMeshBuffers(gpu_.allocator, mesh_);
    destroyPassPipelines(gpu_.device.device, pipelines_);
  }

  const char* name() const override { return "terrain"; }
  void depth(PassContext& pass) override { draw(pass); }
  void color(PassContext& pass) override { draw(pass); }

 private:
  void draw(PassContext& pass) {
    if (mesh_.index_count == 0) return;
    vkCmdBindPipeline(pass.command_buffer, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      pass.select(pipelines_));
    drawMesh(pass.command_buffer, mesh_);
  }

  GpuContext& gpu_;
  PassPipelines pipelines_;
  MeshBuffers mesh_;
};

}  // namespace

std::unique_ptr<RenderModule> createTerrainModule(GpuContext& gpu,
                                                  const std::vector<TerrainChunk>& chunks) {
  return std::make_unique<TerrainModule>(gpu, chunks);
}

}  // namespace polis
