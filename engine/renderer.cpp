// Renderer: the public face (renderer.hpp) over the Vulkan context and the frame pipeline.
#include "engine/renderer.hpp"

#include "engine/frame_pipeline.hpp"
#include "engine/modules/buildings_module.hpp"
#include "engine/modules/ground_module.hpp"
#include "engine/vulkan_context.hpp"

namespace polis {
namespace {

class VulkanRenderer final : public Renderer {
 public:
  explicit VulkanRenderer(const DeviceOptions& options)
      : context_(createVulkanContext(options)),
        frame_(std::make_unique<FramePipeline>(context_->device, context_->allocator,
                                               context_->staging)) {}

  ~VulkanRenderer() override {
    // Modules and targets first: their memory goes back to the allocator the context destroys.
    frame_.reset();
    context_.reset();
  }

  std::string deviceName() const override { return context_->device.properties.deviceName; }

  void setCity(const CityMesh& mesh) override {
    frame_->clearModules();
    GpuContext& gpu = frame_->gpuContext();
    // Buildings before the ground: without a prepass they occlude much of it.
    frame_->addModule(createBuildingsModule(gpu, mesh));
    frame_->addModule(createGroundModule(gpu, mesh.bounds_min, mesh.bounds_max));
  }

  FrameResult render(const Camera& camera, const FrameOptions& options) override {
    return frame_->render(camera, options);
  }

  uint32_t validationMessageCount() const override { return context_->validation_messages.load(); }

 private:
  std::unique_ptr<VulkanContext> context_;
  std::unique_ptr<FramePipeline> frame_;
};

}  // namespace

std::unique_ptr<Renderer> Renderer::create(const DeviceOptions& options) {
  return std::make_unique<VulkanRenderer>(options);
}

}  // namespace polis
