#include "engine/modules/sky_module.hpp"

#include <algorithm>
#include <cstring>

#include "engine/atmosphere_uniforms.hpp"
#include "engine/device.hpp"
#include "engine/modules/uniform_block.hpp"
#include "engine/pipeline.hpp"

namespace polis {
namespace {

static_assert(sizeof(gpu::SkyUniforms) == 64 + 18 * 16, "SkyUniforms: std140 size, update sky_data.h");
static_assert(offsetof(gpu::SkyUniforms, perez) == 64);
static_assert(offsetof(gpu::SkyUniforms, precipitation) == 64 + 16 * 16);
static_assert(offsetof(gpu::SkyUniforms, ground) == 64 + 17 * 16);

// Streaks at full intensity within kPrecipitationBoxM of the camera (precipitation.vert): dense
// enough to read as rain at street level, cheap enough for lavapipe (6 vertices each).
constexpr uint32_t kMaxStreaks = 12000;

VkPipeline createPipeline(GpuContext& gpu, const UniformBlock& block, const char* vertex,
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

// What the sky and the precipitation share: the uniforms written from the frame's atmosphere.
class AtmosphereModule : public RenderModule {
 public:
  explicit AtmosphereModule(GpuContext& gpu) : gpu_(gpu), block_(createUniformBlock(gpu, sizeof(gpu::SkyUniforms))) {}
  ~AtmosphereModule() override {
    vkDestroyPipeline(gpu_.device.device, pipeline_, nullptr);
    destroyUniformBlock(gpu_, block_);
  }

  void prepare(FrameContext& frame) override {
    active_ = frame.options.atmosphere.has_value();
    if (!active_) return;
    const AtmosphereLook look = frameAtmosphere(frame.camera, *frame.options.atmosphere);
    uniforms_ = makeSkyUniforms(look, frame.uniforms.view_proj);
    // The haze the opaque modules fade to, exactly: the frame's, not recomputed.
    uniforms_.haze = frame.uniforms.haze_colour;
    adjust(uniforms_);
    std::memcpy(block_.buffer.data, &uniforms_, sizeof(uniforms_));
  }
  void depth(PassContext&) override {}

 protected:
  virtual void adjust(gpu::SkyUniforms&) {}
  void draw(PassContext& pass, uint32_t vertices) {
    if (!active_ || vertices == 0) return;
    vkCmdBindPipeline(pass.command_buffer, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    bindUniformBlock(pass.command_buffer, block_);
    vkCmdDraw(pass.command_buffer, vertices, 1, 0, 0);
  }

  GpuContext& gpu_;
  UniformBlock block_;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  gpu::SkyUniforms uniforms_{};
  bool active_ = false;
};

class SkyModule final : public AtmosphereModule {
 public:
  explicit SkyModule(GpuContext& gpu) : AtmosphereModule(gpu) {
    // EQUAL against the cleared depth 0: only where nothing was drawn. Without a prepass the
    // later opaque modules overwrite what the sky drew before them (it writes no depth).
    pipeline_ = createPipeline(gpu, block_, "sky.vert", "sky.frag", VK_COMPARE_OP_EQUAL, false);
  }
  const char* name() const override { return "sky"; }
  void color(PassContext& pass) override { draw(pass, 3); }
};

class PrecipitationModule final : public AtmosphereModule {
 public:
  explicit PrecipitationModule(GpuContext& gpu) : AtmosphereModule(gpu) {
    pipeline_ = createPipeline(gpu, block_, "precipitation.vert", "precipitation.frag",
                               VK_COMPARE_OP_GREATER_OR_EQUAL, true);
  }
  const char* name() const override { return "precipitation"; }
  void color(PassContext&) override {}
  void transparent(PassContext& pass) override { draw(pass, streaks_ * 6); }

 private:
  void adjust(gpu::SkyUniforms& u) override {
    const float amount = std::clamp(std::max(u.precipitation.x, u.precipitation.y), 0.0f, 1.0f);
    streaks_ = uint32_t(amount * kMaxStreaks);
    u.precipitation.z = float(streaks_);
  }
  uint32_t streaks_ = 0;
};

}  // namespace

std::unique_ptr<RenderModule> createSkyModule(GpuContext& gpu) { return std::make_unique<SkyModule>(gpu); }

std::unique_ptr<RenderModule> createPrecipitationModule(GpuContext& gpu) {
  return std::make_unique<PrecipitationModule>(gpu);
}

}  // namespace polis
