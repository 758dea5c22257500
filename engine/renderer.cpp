// Renderer: the public face (renderer.hpp) over the Vulkan context and the frame pipeline.
#include "engine/renderer.hpp"

#include <span>
#include <vector>

#include "engine/frame_pipeline.hpp"
#include "engine/staging.hpp"
#include "engine/modules/lamp_glow_module.hpp"
#include "engine/modules/precipitation_module.hpp"
#include "engine/modules/sky_module.hpp"
#include "engine/vulkan_context.hpp"

namespace polis {
namespace {

class VulkanRenderer final : public Renderer {
 public:
  explicit VulkanRenderer(const DeviceOptions& options)
      : context_(createVulkanContext(options)),
        frame_(std::make_unique<FramePipeline>(context_->device, context_->allocator,
                                               context_->staging)) {
    // Both draw nothing unless a frame brings FrameOptions::atmosphere.
    frame_->addModule(createSkyModule(frame_->gpuContext()));
    frame_->addModule(createPrecipitationModule(frame_->gpuContext()));
    frame_->addModule(createLampGlowModule(frame_->gpuContext(), frame_->lights()));
  }

  ~VulkanRenderer() override {
    // Modules and targets first: their memory goes back to the allocator the context destroys.
    frame_.reset();
    context_.reset();
  }

  std::string deviceName() const override { return context_->device.properties.deviceName; }

  void setLights(std::span<const Light> lights, LightSwitch on,
                 std::span<const Light> extra) override {
    frame_->lights().setLights(lights, std::move(on));
    frame_->lights().setExtraLights(extra);
  }

  void finishUploads() override { waitStaging(context_->staging, flushStaging(context_->staging)); }

  GpuMemoryReport gpuMemory() const override {
    const MemoryAllocator& allocator = context_->allocator;
    GpuMemoryReport report;
    for (int k = 0; k < kMemoryKindCount; ++k)
      report.kinds.push_back({kMemoryKindNames[k], allocator.live_bytes[k], allocator.peak_bytes[k]});
    report.peak_total_bytes = allocator.peak_total_bytes;
    report.block_bytes = memoryStats(allocator).block_bytes;
    return report;
  }

  FrameResult render(const Camera& camera, const FrameOptions& options) override {
    return frame_->render(camera, options);
  }

  RenderModule* findModule(std::string_view name) override { return frame_->findModule(name); }

  RenderModule& addModule(const ModuleRegistration& registration,
                          std::unique_ptr<RenderModule> module) override {
    RenderModule& placed = *module;
    frame_->setModule(registration, std::move(module));
    return placed;
  }

  void removeModule(std::string_view name) override {
    frame_->setModule(engineModule(name), nullptr);
  }

  GpuContext& gpuContext() override { return frame_->gpuContext(); }

  uint32_t validationMessageCount() const override { return context_->validation_messages.load(); }
  VulkanContext& vulkanContext() override { return *context_; }
  const RenderTargets& renderTargets() const override { return frame_->targets(); }

 private:
  std::unique_ptr<VulkanContext> context_;
  std::unique_ptr<FramePipeline> frame_;
};

}  // namespace

std::unique_ptr<Renderer> Renderer::create(const DeviceOptions& options) {
  return std::make_unique<VulkanRenderer>(options);
}

}  // namespace polis
