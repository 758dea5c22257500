#pragma once
// What the sky and the precipitation modules share: a uniform block written each frame from
// FrameOptions::atmosphere (none: they draw nothing) and one pipeline over it.
#include <vulkan/vulkan.h>

#include "engine/modules/uniform_block.hpp"
#include "engine/render_module.hpp"
#include "shaders/shared/sky_data.h"

namespace polis {

// A pipeline of two shader files (names in shaders/) over the block, drawn without vertex
// buffers, depth writes off.
VkPipeline createAtmospherePipeline(GpuContext& gpu, const UniformBlock& block, const char* vertex,
                                    const char* fragment, VkCompareOp compare, bool blend);

// What the sky and the precipitation share: the uniforms written from the frame's atmosphere.
class AtmosphereModule : public RenderModule {
 public:
  explicit AtmosphereModule(GpuContext& gpu);
  ~AtmosphereModule() override;

  void prepare(FrameContext& frame) override;
  void depth(PassContext&) override {}

 protected:
  virtual void adjust(gpu::SkyUniforms&) {}
  void draw(PassContext& pass, uint32_t vertices);

  GpuContext& gpu_;
  UniformBlock block_;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  gpu::SkyUniforms uniforms_{};
  bool active_ = false;
};

}  // namespace polis
