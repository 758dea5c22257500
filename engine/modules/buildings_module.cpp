#include "engine/modules/buildings_module.hpp"

#include "engine/device.hpp"
#include "engine/modules/mesh_buffers.hpp"

namespace polis {
namespace {

class BuildingsModule final : public RenderModule {
 public:
  BuildingsModule(GpuContext& gpu, const CityMesh& mesh)
      : gpu_(gpu),
        pipelines_(createCityVertexPipelines(gpu, "mesh.frag")),
        mesh_(uploadMesh(gpu, mesh.vertices, mesh.indices)) {}

  ~BuildingsModule() override {
    destroyMeshBuffers(gpu_.allocator, mesh_);
    destroyPassPipelines(gpu_.device.device, pipelines_);
  }

  const char* name() const override { return "buildings"; }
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

std::unique_ptr<RenderModule> createBuildingsModule(GpuContext& gpu, const CityMesh& mesh) {
  return std::make_unique<BuildingsModule>(gpu, mesh);
}

}  // namespace polis
