// Renderer: the public face (renderer.hpp) over the Vulkan context and the frame pipeline.
#include "engine/renderer.hpp"

#include <glm/common.hpp>

#include "city/ground_layers.hpp"
#include "city/terrain.hpp"
#include "engine/frame_pipeline.hpp"
#include "engine/staging.hpp"
#include "engine/modules/buildings_module.hpp"
#include "engine/modules/ground_layers_module.hpp"
#include "engine/modules/ground_module.hpp"
#include "engine/modules/terrain_module.hpp"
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

  void finishUploads() override { waitStaging(context_->staging, flushStaging(context_->staging)); }

  // Modules by name, each in its place: buildings before the ground (without a prepass they
  // occlude much of it), then the terrain or the flat quad, then the layers on top of it.
  void setCity(const CityMesh& mesh) override {
    GpuContext& gpu = frame_->gpuContext();
    city_min_ = mesh.bounds_min;
    city_max_ = mesh.bounds_max;
    frame_->replaceModule("buildings", createBuildingsModule(gpu, mesh));
    if (!has_terrain_) replaceFlatGround();
  }

  void setGround(const GroundScene& ground) override {
    GpuContext& gpu = frame_->gpuContext();
    has_terrain_ = ground.terrain && !ground.terrain->empty();
    has_layers_ = ground.layers && !ground.layers->indices.empty();
    if (has_layers_) {
      layers_min_ = ground.layers->bounds_min;
      layers_max_ = ground.layers->bounds_max;
    }
    if (has_terrain_) {
      frame_->replaceModule("ground", nullptr);
      frame_->replaceModule("terrain", createTerrainModule(gpu, *ground.terrain));
    } else {
      frame_->replaceModule("terrain", nullptr);
      replaceFlatGround();
    }
    frame_->replaceModule("ground layers",
                          has_layers_ ? createGroundLayersModule(gpu, *ground.layers) : nullptr);
  }

  FrameResult render(const Camera& camera, const FrameOptions& options) override {
    return frame_->render(camera, options);
  }

  uint32_t validationMessageCount() const override { return context_->validation_messages.load(); }

 private:
  // The flat quad covers the city and its ground layers (which reach beyond the buildings).
  void replaceFlatGround() {
    const glm::vec3 lo = has_layers_ ? glm::min(city_min_, layers_min_) : city_min_;
    const glm::vec3 hi = has_layers_ ? glm::max(city_max_, layers_max_) : city_max_;
    frame_->replaceModule("ground", createGroundModule(frame_->gpuContext(), lo, hi));
  }

  std::unique_ptr<VulkanContext> context_;
  std::unique_ptr<FramePipeline> frame_;
  bool has_terrain_ = false;
  bool has_layers_ = false;
  glm::vec3 city_min_{0}, city_max_{0};
  glm::vec3 layers_min_{0}, layers_max_{0};
};

}  // namespace

std::unique_ptr<Renderer> Renderer::create(const DeviceOptions& options) {
  return std::make_unique<VulkanRenderer>(options);
}

}  // namespace polis
