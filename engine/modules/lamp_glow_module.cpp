#include "engine/modules/lamp_glow_module.hpp"

#include "engine/device.hpp"
#include "engine/light_clusters.hpp"
#include "engine/pipeline.hpp"
#include "engine/vk_check.hpp"
#include "shaders/shared/lamp_glow.h"

namespace polis {
namespace {

class LampGlowModule final : public RenderModule {
 public:
  LampGlowModule(GpuContext& gpu, const LightClusters& lights) : gpu_(gpu), lights_(lights) {
    VkDevice vk = gpu.device.device;
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = 1;
    info.pSetLayouts = &gpu.frame_set_layout;
    VK_CHECK(vkCreatePipelineLayout(vk, &info, nullptr, &layout_));
    GraphicsPipelineDesc desc;
    desc.vertex = createShaderModule(vk, "lamp_glow.vert");
    desc.fragment = createShaderModule(vk, "lamp_glow.frag");
    desc.layout = layout_;
    desc.vertex_input.bindings.push_back(
        {gpu::kLampGlowBinding, sizeof(gpu::LampGlow), VK_VERTEX_INPUT_RATE_INSTANCE});
    desc.vertex_input.attributes = {
        {gpu::kLampGlowPositionLocation, gpu::kLampGlowBinding, VK_FORMAT_R32G32B32A32_SFLOAT,
         offsetof(gpu::LampGlow, position_radius)},
        {gpu::kLampGlowColourLocation, gpu::kLampGlowBinding, VK_FORMAT_R32G32B32A32_SFLOAT,
         offsetof(gpu::LampGlow, colour)}};
    desc.cull_mode = VK_CULL_MODE_NONE;
    desc.color_format = gpu.color_format;
    desc.depth_format = gpu.depth_format;
    desc.depth_compare = VK_COMPARE_OP_GREATER_OR_EQUAL;
    desc.depth_write = false;
    desc.alpha_blend = true;
    pipeline_ = createGraphicsPipeline(vk, desc);
    vkDestroyShaderModule(vk, desc.vertex, nullptr);
    vkDestroyShaderModule(vk, desc.fragment, nullptr);
  }
  ~LampGlowModule() override {
    vkDestroyPipeline(gpu_.device.device, pipeline_, nullptr);
    vkDestroyPipelineLayout(gpu_.device.device, layout_, nullptr);
  }

  const char* name() const override { return "lamp_glow"; }
  void prepare(FrameContext& frame) override {
    // Lights off (or none on): the buffer holds an older selection, or nothing.
    count_ = frame.options.lights == LightMode::Off || frame.uniforms.lights.x == 0 ? 0 : lights_.glowCount();
  }
  void depth(PassContext&) override {}
  void color(PassContext&) override {}
  void transparent(PassContext& pass) override {
    if (count_ == 0) return;
    vkCmdBindPipeline(pass.command_buffer, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    const VkBuffer buffer = lights_.glowBuffer();
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(pass.command_buffer, gpu::kLampGlowBinding, 1, &buffer, &offset);
    vkCmdDraw(pass.command_buffer, 6, count_, 0, 0);
  }

 private:
  GpuContext& gpu_;
  const LightClusters& lights_;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  uint32_t count_ = 0;
};

}  // namespace

std::unique_ptr<RenderModule> createLampGlowModule(GpuContext& gpu, const LightClusters& lights) {
  return std::make_unique<LampGlowModule>(gpu, lights);
}

}  // namespace polis
