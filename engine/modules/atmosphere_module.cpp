#include "engine/modules/atmosphere_module.hpp"

#include <cstring>

#include "engine/atmosphere_uniforms.hpp"
#include "engine/device.hpp"
#include "engine/pipeline.hpp"

namespace polis {

static_assert(sizeof(gpu::SkyUniforms) == 64 + 18 * 16,
              "SkyUniforms: std140 size, update sky_data.h");
static_assert(offsetof(gpu::SkyUniforms, perez) == 64);
static_assert(offsetof(gpu::SkyUniforms, precipitation) == 64 + 16 * 16);
static_assert(offsetof(gpu::SkyUniforms, ground) == 64 + 17 * 16);

VkPipeline createAtmospherePipeline(GpuContext& gpu, const UniformBlock& block, const char* vertex,
                                    const char* fragment, VkCompareOp compare, bool blend) {
  VkDevice vk = gpu.device.device;
  GraphicsPipelineDesc desc;
  desc.vertex = createShaderModule(vk, vertex);
  desc.fragment = createShaderModule(vk, fragment);
  desc.layout = block.pipeline_layout;
  desc.cull_mode = VK_CULL_MODE_NONE;
  desc.color_format = gpu.color_format;
  desc.depth_format = gpu.depth_format;
  desc.depth_compare = compare;
  desc.depth_write = false;
  desc.alpha_blend = blend;
  VkPipeline pipeline = createGraphicsPipeline(vk, desc);
  vkDestroyShaderModule(vk, desc.vertex, nullptr);
  vkDestroyShaderModule(vk, desc.fragment, nullptr);
  return pipeline;
}

namespace {
constexpr std::string_view kSkyShaders[] = {"sky.vert", "sky.frag", "precipitation.vert",
                                            "precipitation.frag"};
}  // namespace

AtmosphereModule::AtmosphereModule(GpuContext& gpu)
    : gpu_(gpu), block_(createUniformBlock(gpu, sizeof(gpu::SkyUniforms), kSkyShaders)) {}

AtmosphereModule::~AtmosphereModule() {
  vkDestroyPipeline(gpu_.device.device, pipeline_, nullptr);
  destroyUniformBlock(gpu_, block_);
}

void AtmosphereModule::prepare(FrameContext& frame) {
  active_ = frame.options.atmosphere.has_value();
  if (!active_) return;
  const AtmosphereLook look = frameAtmosphere(frame.camera, *frame.options.atmosphere);
  uniforms_ = makeSkyUniforms(look, frame.uniforms.view_proj);
  // The haze the opaque modules fade to, exactly: the frame's, not recomputed.
  uniforms_.haze = frame.uniforms.haze_colour;
  adjust(uniforms_);
  std::memcpy(block_.buffer.data, &uniforms_, sizeof(uniforms_));
}

void AtmosphereModule::draw(PassContext& pass, uint32_t vertices) {
  if (!active_ || vertices == 0) return;
  vkCmdBindPipeline(pass.command_buffer, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
  bindUniformBlock(pass.command_buffer, block_);
  vkCmdDraw(pass.command_buffer, vertices, 1, 0, 0);
}

}  // namespace polis
