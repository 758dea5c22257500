#include "engine/modules/instanced_module.hpp"

#include <vector>

#include "engine/device.hpp"
#include "engine/modules/mesh_buffers.hpp"
#include "engine/staging.hpp"

namespace polis {
namespace {

struct ModelDraw {
  MeshBuffers mesh;
  VkDeviceSize first_instance_byte = 0;  // offset of its instances in the instance buffer
  uint32_t instance_count = 0;
};

class InstancedModule final : public RenderModule {
 public:
  InstancedModule(GpuContext& gpu, const char* name, std::span<const InstancedMesh> meshes)
      : gpu_(gpu), name_(name) {
    std::vector<gpu::InstanceData> instances;
    for (const InstancedMesh& mesh : meshes) {
      if (mesh.indices.empty() || mesh.vertices.empty() || mesh.instances.empty()) continue;
      ModelDraw draw;
      draw.mesh = uploadMesh(gpu, mesh.vertices, mesh.indices);
      draw.first_instance_byte = instances.size() * sizeof(gpu::InstanceData);
      draw.instance_count = static_cast<uint32_t>(mesh.instances.size());
      for (const InstancePlacement& p : mesh.instances)
        instances.push_back({glm::vec4(p.position, p.height_m),
                             glm::vec4(p.horizontal_scale_m, p.rotation_rad, 0, 0)});
      draws_.push_back(draw);
    }
    if (instances.empty()) return;
    const VkDeviceSize bytes = instances.size() * sizeof(gpu::InstanceData);
    instances_ = createBuffer(gpu.allocator, bytes,
                              VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                              MemoryUsage::DeviceLocal);
    stageBufferUpload(gpu.staging, instances_.buffer, 0, instances.data(), bytes);
    pipelines_ = createPipelines();
  }

  ~InstancedModule() override {
    for (ModelDraw& draw : draws_) destroyMeshBuffers(gpu_.allocator, draw.mesh);
    if (instances_.buffer) destroyBuffer(gpu_.allocator, instances_);
    if (pipelines_.depth) destroyPassPipelines(gpu_.device.device, pipelines_);
  }

  const char* name() const override { return name_; }
  void depth(PassContext& pass) override { draw(pass); }
  void color(PassContext& pass) override { draw(pass); }

 private:
  PassPipelines createPipelines() {
    VkDevice device = gpu_.device.device;
    GraphicsPipelineDesc desc;
    desc.vertex = createShaderModule(device, "instanced.vert");
    desc.fragment = createShaderModule(device, "mesh.frag");
    desc.layout = gpu_.frame_layout;
    desc.vertex_input = instancedVertexInput();
    desc.color_format = gpu_.color_format;
    desc.depth_format = gpu_.depth_format;
    PassPipelines pipelines = createPassPipelines(device, desc);
    vkDestroyShaderModule(device, desc.vertex, nullptr);
    vkDestroyShaderModule(device, desc.fragment, nullptr);
    return pipelines;
  }

  void draw(PassContext& pass) {
    if (draws_.empty() || !instances_.buffer) return;
    vkCmdBindPipeline(pass.command_buffer, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      pass.select(pipelines_));
    for (const ModelDraw& draw : draws_) {
      bindMesh(pass.command_buffer, draw.mesh);
      vkCmdBindVertexBuffers(pass.command_buffer, gpu::kInstanceBinding, 1, &instances_.buffer,
                             &draw.first_instance_byte);
      vkCmdDrawIndexed(pass.command_buffer, draw.mesh.index_count, draw.instance_count, 0, 0, 0);
    }
  }

  GpuContext& gpu_;
  const char* name_;
  std::vector<ModelDraw> draws_;
  Buffer instances_;
  PassPipelines pipelines_;
};

}  // namespace

std::unique_ptr<RenderModule> createInstancedModule(GpuContext& gpu, const char* name,
                                                    std::span<const InstancedMesh> meshes) {
  return std::make_unique<InstancedModule>(gpu, name, meshes);
}

}  // namespace polis
