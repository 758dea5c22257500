#include "engine/modules/ground_layers_module.hpp"

#include <algorithm>

#include <vector>

#include "engine/device.hpp"
#include "engine/modules/mesh_buffers.hpp"

namespace polis {
namespace {

struct RankedDraw {
  uint32_t first_index = 0;
  uint32_t index_count = 0;
  uint32_t rank = 0;
  bool casts = false;  // stands above the ground (bridges): in the sun's shadow maps
};

class RankedLayers final : public RenderModule {
 public:
  RankedLayers(GpuContext& gpu, const LayeredMeshInput& layers)
      : gpu_(gpu),
        pipelines_(createCityVertexPipelines(gpu, "mesh.frag", {kBiasConstantPerRank, kBiasSlopePerRank})),
        mesh_(uploadMesh(gpu, layers.vertices, layers.indices)) {
    // Ranks follow the mesh's draw order (layer, then material: bottom to top). Only the
    // order matters, so materials a scene lacks take no rank and the top bias stays small.
    for (const LayerDraw& g : layers.draws) {
      if (g.index_count == 0) continue;
      const auto rank = static_cast<uint32_t>(draws_.size() + 1);
      draws_.push_back({g.first_index, g.index_count, rank, g.casts_shadows});
    }
  }

  ~RankedLayers() override {
    destroyMeshBuffers(gpu_.allocator, mesh_);
    destroyPassPipelines(gpu_.device.device, pipelines_);
  }

  const char* name() const override { return "ground layers"; }
  void depth(PassContext& pass) override { draw(pass); }
  void color(PassContext& pass) override { draw(pass); }

 private:
  // The same commands in every camera pass: EQUAL depends on it. The sun's shadow maps get
  // only what stands above the ground: a layer lying on the terrain shadows nothing, and the
  // city's whole ground drawn into every cascade was a large share of the shadow passes.
  void draw(PassContext& pass) {
    if (mesh_.index_count == 0 || draws_.empty()) return;
    const bool shadow = pass.kind == PassKind::Shadow;
    if (shadow && std::none_of(draws_.begin(), draws_.end(), [](const RankedDraw& d) { return d.casts; }))
      return;
    VkCommandBuffer cmd = pass.command_buffer;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.select(pipelines_));
    bindMesh(cmd, mesh_);
    for (const RankedDraw& d : draws_) {
      if (shadow && !d.casts) continue;
      // The lift orders layers for the camera's EQUAL test; a shadow map needs none.
      drawIndexRange(cmd, d.first_index, d.index_count, shadow ? 0 : d.rank);
    }
  }

  GpuContext& gpu_;
  PassPipelines pipelines_;
  MeshBuffers mesh_;
  std::vector<RankedDraw> draws_;
};

}  // namespace

std::unique_ptr<RenderModule> createGroundLayersModule(GpuContext& gpu, const LayeredMeshInput& layers) {
  return std::make_unique<RankedLayers>(gpu, layers);
}

void GroundLayersModule::set(const LayeredMeshInput& layers) {
  const MemoryKindScope kind(gpu_.allocator, MemoryKind::GroundLayers);
  if (layers.indices.empty()) {
    replace(nullptr);
    return;
  }
  bounds_min_ = layers.bounds_min;
  bounds_max_ = layers.bounds_max;
  replace(createGroundLayersModule(gpu_, layers));
}

}  // namespace polis
