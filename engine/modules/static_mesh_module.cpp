#include "engine/modules/static_mesh_module.hpp"

#include "engine/device.hpp"
#include "engine/modules/mesh_buffers.hpp"

namespace polis {
namespace {

class StaticMeshModule final : public RenderModule {
 public:
  StaticMeshModule(GpuContext& gpu, const char* name, const char* fragment_shader,
                   std::span<const CityVertex> vertices, std::span<const uint32_t> indices)
      : gpu_(gpu),
        name_(name),
        pipelines_(createCityVertexPipelines(gpu, fragment_shader)),
        mesh_(uploadMesh(gpu, vertices, indices)) {}

  ~StaticMeshModule() override {
    destroyMeshBuffers(gpu_.allocator, mesh_);
    destroyPassPipelines(gpu_.device.device, pipelines_);
  }

  const char* name() const override { return name_; }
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
  const char* name_;
  PassPipelines pipelines_;
  MeshBuffers mesh_;
};

}  // namespace

std::unique_ptr<RenderModule> createStaticMeshModule(GpuContext& gpu, const char* name,
                                                     const char* fragment_shader,
                                                     std::span<const CityVertex> vertices,
                                                     std::span<const uint32_t> indices) {
  return std::make_unique<StaticMeshModule>(gpu, name, fragment_shader, vertices, indices);
}

}  // namespace polis
