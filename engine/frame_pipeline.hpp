#pragma once
// One frame, start to finish, as frame graph passes (engine/frame_graph.hpp): prepare -> cull
// -> light clusters -> shadow cascades -> depth prepass -> colour (+ transparent) -> after
// colour -> detail -> readbacks; the barriers between them are derived from their declared
// resources.
// Frames are synchronous (render() returns after the GPU finished and the image is read back),
// so one set of per-frame resources suffices and modules may be replaced between frames.
#include <vulkan/vulkan.h>

#include <memory>
#include <string_view>
#include <vector>

#include "engine/frame_graph.hpp"
#include "engine/module_registry.hpp"
#include "engine/render_module.hpp"
#include "engine/light_clusters.hpp"
#include "engine/render_targets.hpp"
#include "engine/shadow_maps.hpp"
#include "engine/statistics_queries.hpp"
#include "engine/timestamps.hpp"

namespace polis {

class FramePipeline {
 public:
  FramePipeline(const Device& device, MemoryAllocator& allocator, StagingRing& staging);
  ~FramePipeline();
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;

  // For creating modules; valid as long as this pipeline.
  GpuContext& gpuContext() { return gpu_; }
  // The targets of the last render() (empty before the first).
  const RenderTargets& targets() const { return targets_; }

  // Modules draw in their registered draw order (engine/module_registry.hpp). No frame is in
  // flight between render() calls, so replacing them is safe.
  // Places or replaces the module of registration.name; a null `module` removes it.
  void setModule(const ModuleRegistration& registration, std::unique_ptr<RenderModule> module);
  // The same for the engine's own modules, registered by name (module_registry.cpp).
  void addModule(std::unique_ptr<RenderModule> module);
  void replaceModule(std::string_view name, std::unique_ptr<RenderModule> module);
  RenderModule* findModule(std::string_view name);
  void clearModules();
  // Local lights (engine/light_clusters.hpp): the city's, switched per frame, and extras
  // always on.
  LightClusters& lights() { return *lights_; }

  // Waits on the GPU for every upload staged so far, then renders. width/height in [1, 16384].
  FrameResult render(const Camera& camera, const FrameOptions& options);

 private:
  void ensureTargets(VkExtent2D extent);
  void recordFrame(VkCommandBuffer command_buffer, const Camera& camera,
                   const FrameOptions& options, const gpu::FrameUniforms& uniforms);
  void recordPass(VkCommandBuffer command_buffer, PassKind kind, bool clear_depth);
  // `uses` plus what every module taking part in `pass` declares for it.
  std::vector<ResourceUse> moduleUses(uint32_t pass, const FrameContext& frame,
                                      std::vector<ResourceUse> uses);

  const Device& device_;
  MemoryAllocator& allocator_;
  StagingRing& staging_;
  GpuContext gpu_;

  std::vector<VkDescriptorSetLayoutBinding> frame_set_bindings_;  // reflected from the shaders
  VkDescriptorSetLayout frame_set_layout_ = VK_NULL_HANDLE;
  VkPipelineLayout frame_layout_ = VK_NULL_HANDLE;
  VkDescriptorPool descriptor_pool_ = VK_NULL_HANDLE;
  VkDescriptorSet frame_set_ = VK_NULL_HANDLE;
  Buffer uniforms_;  // Upload memory, written by the host before each submit
  Buffer counters_;  // gpu::FrameCounters, cleared and written when pipeline_statistics
  Buffer counters_readback_;

  VkCommandPool command_pool_ = VK_NULL_HANDLE;
  VkCommandBuffer command_buffer_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;

  RenderTargets targets_;
  TimestampQueries timestamps_;
  glm::vec4 sky_{0};  // this frame's clear colour (the haze colour, darker at night)
  StatisticsQueries statistics_;
  VkPipeline query_anchor_pipeline_ = VK_NULL_HANDLE;  // bound before statistics queries begin
  // polis bench's fill-limit reference: one trivial full-screen shade in place of the modules'.
  VkPipeline fill_reference_pipeline_ = VK_NULL_HANDLE;
  bool fill_reference_frame_ = false;
  RenderModule::FrameRequests frame_requests_;  // this frame's, from every module

  std::vector<std::unique_ptr<RenderModule>> modules_;  // sorted by draw order
  std::vector<int> draw_orders_;                        // modules_[i]'s, ascending
  std::unique_ptr<LightClusters> lights_;
  std::unique_ptr<ShadowMaps> shadows_;

  FrameGraph graph_;
  ResourceId color_id_ = 0, depth_id_ = 0, targets_readback_id_ = 0, shadow_map_id_ = 0,
             light_lists_id_ = 0, lights_readback_id_ = 0, cull_draws_id_ = 0, counters_id_ = 0,
             counters_readback_id_ = 0;
};

// The uniforms for a camera and options (sun normalised, default look from scene_look.hpp).
gpu::FrameUniforms makeFrameUniforms(const Camera& camera, const FrameOptions& options);

}  // namespace polis
