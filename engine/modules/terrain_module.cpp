#include "engine/modules/terrain_module.hpp"

#include "engine/device.hpp"
#include "engine/gpu_cull.hpp"
#include "engine/modules/culled_ranges.hpp"
#include "engine/modules/mesh_buffers.hpp"

namespace polis {
namespace {

// Bounds grow by this much before the test: the GPU tests in float, and a chunk dropped by
// mistake would leave a hole in the ground.
constexpr float kBoundsMarginM = 1.0f;

class TerrainChunks final : public RenderModule {
 public:
  TerrainChunks(GpuContext& gpu, const MeshInput& terrain)
      : gpu_(gpu), pipelines_(createCityVertexPipelines(gpu, "mesh.frag")),
        cull_pipeline_(createCullPipeline(gpu.device.device)) {
    mesh_ = uploadMesh(gpu, terrain.vertices, terrain.indices);
    if (mesh_.index_count > 0)
      cull_ = createRangeCullBatch(gpu, cull_pipeline_, terrain.vertices, terrain.indices,
                                   terrain.objects, kBoundsMarginM);
  }

  ~TerrainChunks() override {
    destroyMeshBuffers(gpu_.allocator, mesh_);
    destroyCullBatch(gpu_.allocator, gpu_.device.device, cull_);
    destroyPassPipelines(gpu_.device.device, pipelines_);
    destroyCullPipeline(gpu_.device.device, cull_pipeline_);
  }

  const char* name() const override { return "terrain"; }

  // Culls once per frame, so the prepass and the colour pass draw the same chunks: EQUAL
  // depends on it.
  void prepare(FrameContext& frame) override {
    culled_ = frame.options.cull;
  }

  void cull(FrameContext& frame) override {
    if (!culled_) return;
    const CullBatch* batches[] = {&cull_};
    recordCull(frame.command_buffer, cull_pipeline_, batches,
               cullView(frame.uniforms.view_proj, frame.camera.position));
  }

  uint32_t passes() const override { return kOpaquePasses | kPassCull; }
  void depth(PassContext& pass) override { draw(pass); }
  void color(PassContext& pass) override { draw(pass); }

  void reportCulling(std::vector<CullCount>& counts) const override {
    const uint32_t drawn = culled_ ? readCullCounts(cull_).x : cull_.object_count;
    counts.push_back({"terrain chunks", drawn, cull_.object_count, {drawn, 0, 0}});
  }

 private:
  void draw(PassContext& pass) {
    if (mesh_.index_count == 0) return;
    vkCmdBindPipeline(pass.command_buffer, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      pass.select(pipelines_));
    if (!culled_ || !pass.viewCulled()) {
      drawMesh(pass.command_buffer, mesh_);
      return;
    }
    bindMesh(pass.command_buffer, mesh_);
    drawCulledRanges(pass.command_buffer, cull_);
  }

  GpuContext& gpu_;
  PassPipelines pipelines_;
  CullPipeline cull_pipeline_;
  MeshBuffers mesh_;
  CullBatch cull_;
  bool culled_ = false;
};

}  // namespace

std::unique_ptr<RenderModule> createTerrainModule(GpuContext& gpu, const MeshInput& terrain) {
  return std::make_unique<TerrainChunks>(gpu, terrain);
}

void TerrainModule::set(const MeshInput& terrain) {
  const MemoryKindScope kind(gpu_.allocator, MemoryKind::Terrain);
  replace(createTerrainModule(gpu_, terrain));
}

}  // namespace polis
