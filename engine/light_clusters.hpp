#pragma once
// The GPU side of clustered Forward+: the light buffer (written by the host per frame, only
// the lights that are on), the per-cluster counts and index lists, and the compute pass that
// builds them (shaders/light_clusters.comp). Owned by the frame pipeline, bound in the frame
// set at kLightsBinding, kClusterCountsBinding and kClusterIndicesBinding.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>
#include <vector>

#include "engine/input/lights.hpp"
#include "engine/light_options.hpp"
#include "engine/resources.hpp"
#include "shaders/shared/lamp_glow.h"
#include "shaders/shared/light_data.h"

namespace polis {

struct Device;
struct MemoryAllocator;

// One light as the shaders read it (cosines of the spot angles, colour times intensity).
gpu::GpuLight toGpuLight(const Light& light);

class LightClusters {
 public:
  // frame_layout: the frame set's pipeline layout, whose set layout includes the light
  // bindings for the compute stage.
  LightClusters(const Device& device, MemoryAllocator& allocator, VkPipelineLayout frame_layout);
  ~LightClusters();
  LightClusters(const LightClusters&) = delete;
  LightClusters& operator=(const LightClusters&) = delete;

  // The scene's lights, copied, and the rule select() asks which are on (no rule: all on).
  void setLights(std::span<const Light> lights, LightSwitch on);
  // Extra lights that are always on (benchmarks, tests); replaces the previous extras.
  void setExtraLights(std::span<const Light> lights);
  // Uploads the lights on at this darkness, hour and weekday (skipped when nothing changed);
  // returns how many. May reallocate the light buffer: call before updateDescriptors().
  uint32_t select(float night, float local_hour, int weekday);
  // Resizes the cluster buffers for `grid` when it changed.
  void ensureGrid(const ClusterGrid& grid);
  // Points the frame set's light bindings at the current buffers when they changed (or
  // always when `force`). No frame may be in flight.
  void updateDescriptors(VkDescriptorSet frame_set, bool force = false);

  // Outside rendering, frame set bound for compute: clears the counts and assigns `count`
  // lights, with barriers to the fragment shaders that read the lists.
  void recordBuild(VkCommandBuffer command_buffer, VkDescriptorSet frame_set, uint32_t count);
  // After the frame's fragment work: copies counts and indices to host buffers.
  void recordReadback(VkCommandBuffer command_buffer);
  ClusterReadback readback() const;  // after the frame completed

  // The selected lights that are seen glowing (Light::glow_radius_m > 0), as
  // gpu::LampGlow instances in a host-visible vertex buffer.
  VkBuffer glowBuffer() const { return glows_.buffer; }
  uint32_t glowCount() const { return uint32_t(glow_selected_.size()); }

 private:
  void destroyClusterBuffers();

  const Device& device_;
  MemoryAllocator& allocator_;
  VkPipelineLayout layout_;
  VkPipeline pipeline_ = VK_NULL_HANDLE;

  std::vector<Light> scene_lights_;
  LightSwitch on_;
  std::vector<Light> extra_;
  std::vector<gpu::GpuLight> selected_;
  bool selection_valid_ = false;
  float last_night_ = -1, last_hour_ = -1;
  int last_weekday_ = -1;

  std::vector<gpu::LampGlow> glow_selected_;
  Buffer glows_;   // Upload, persistently mapped
  std::size_t glow_capacity_ = 0;
  Buffer lights_;  // Upload, persistently mapped
  std::size_t light_capacity_ = 0;
  ClusterGrid grid_{};
  uint32_t cluster_count_ = 0;
  Buffer counts_, indices_;
  Buffer counts_readback_, indices_readback_;
  bool descriptors_stale_ = true;
};

}  // namespace polis
