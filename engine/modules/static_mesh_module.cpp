#include "engine/modules/static_mesh_module.hpp"

#include <vector>

#include "engine/device.hpp"
#include "engine/modules/mesh_buffers.hpp"

namespace polis {
namespace {

class StaticMeshModuleImpl final : public StaticMeshModule {
 public:
  StaticMeshModuleImpl(GpuContext& gpu, const char* name, const char* fragment_shader)
      : gpu_(gpu), name_(name), pipelines_(createCityVertexPipelines(gpu, fragment_shader)) {}

  ~StaticMeshModuleImpl() override {
    for (MeshBuffers& piece : pieces_) destroyMeshBuffers(gpu_.allocator, piece);
    destroyPassPipelines(gpu_.device.device, pipelines_);
  }

  void append(std::span<const CityVertex> vertices, std::span<const uint32_t> indices) override {
    if (indices.empty()) return;
    pieces_.push_back(uploadMesh(gpu_, vertices, indices));
  }

  const char* name() const override { return name_; }
  void depth(PassContext& pass) override { draw(pass); }
  void color(PassContext& pass) override { draw(pass); }

 private:
  void draw(PassContext& pass) {
    if (pieces_.empty()) return;
    vkCmdBindPipeline(pass.command_buffer, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      pass.select(pipelines_));
    for (const MeshBuffers& piece : pieces_) drawMesh(pass.command_buffer, piece);
  }

  GpuContext& gpu_;
  const char* name_;
  PassPipelines pipelines_;
  std::vector<MeshBuffers> pieces_;
};

}  // namespace

std::unique_ptr<StaticMeshModule> createStaticMeshModule(GpuContext& gpu, const char* name,
                                                         const char* fragment_shader,
                                                         std::span<const CityVertex> vertices,
                                                         std::span<const uint32_t> indices) {
  auto module = std::make_unique<StaticMeshModuleImpl>(gpu, name, fragment_shader);
  module->append(vertices, indices);
  return module;
}

}  // namespace polis
