#include "engine/modules/terrain_module.hpp"

#include <vector>

#include "engine/device.hpp"
#include "engine/frustum.hpp"
#include "engine/modules/mesh_buffers.hpp"

namespace polis {
namespace {

// Bounds grow by this much before the test: float view-projection error at city distances is
// millimetres, and a chunk dropped by mistake would leave a hole in the ground.
constexpr float kBoundsMarginM = 1.0f;

struct ChunkRange {
  uint32_t first_index = 0;
  uint32_t index_count = 0;
  glm::vec3 lo{0}, hi{0};
};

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
      if (chunk.indices.empty()) continue;
      const auto base = static_cast<uint32_t>(vertices.size());
      ChunkRange range;
      range.first_index = static_cast<uint32_t>(indices.size());
      range.index_count = static_cast<uint32_t>(chunk.indices.size());
      range.lo = chunk.bounds_min - glm::vec3(kBoundsMarginM);
      range.hi = chunk.bounds_max + glm::vec3(kBoundsMarginM);
      chunks_.push_back(range);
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

  // Culls once per frame, so the prepass and the colour pass draw the same ranges: EQUAL
  // depends on it. Neighbouring visible chunks are adjacent in the index buffer and merge
  // into one draw.
  void prepare(FrameContext& frame) override {
    draws_.clear();
    const Frustum frustum = frustumFromViewProjection(frame.uniforms.view_proj);
    uint32_t drawn = 0;
    for (const ChunkRange& c : chunks_) {
      if (!mayBeVisible(frustum, c.lo, c.hi)) continue;
      ++drawn;
      if (!draws_.empty() && draws_.back().first + draws_.back().count == c.first_index) {
        draws_.back().count += c.index_count;
      } else {
        draws_.push_back({c.first_index, c.index_count});
      }
    }
    if (frame.culling) {
      frame.culling->push_back({"terrain chunks", drawn, static_cast<uint32_t>(chunks_.size())});
    }
  }

  void depth(PassContext& pass) override { draw(pass); }
  void color(PassContext& pass) override { draw(pass); }

 private:
  struct Draw {
    uint32_t first, count;
  };

  void draw(PassContext& pass) {
    if (mesh_.index_count == 0 || draws_.empty()) return;
    vkCmdBindPipeline(pass.command_buffer, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      pass.select(pipelines_));
    bindMesh(pass.command_buffer, mesh_);
    for (const Draw& d : draws_) drawIndexRange(pass.command_buffer, d.first, d.count);
  }

  GpuContext& gpu_;
  PassPipelines pipelines_;
  MeshBuffers mesh_;
  std::vector<ChunkRange> chunks_;
  std::vector<Draw> draws_;
};

}  // namespace

std::unique_ptr<RenderModule> createTerrainModule(GpuContext& gpu,
                                                  const std::vector<TerrainChunk>& chunks) {
  return std::make_unique<TerrainModule>(gpu, chunks);
}

}  // namespace polis
