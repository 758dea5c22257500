#pragma once
// The cascaded sun shadow maps on the GPU: a 2D-array depth image (one layer per cascade), the
// compare sampler and ShadowUniforms every colour shader reads (frame set bindings 5 and 6,
// shaders/shared/shadow_data.h), and one depth pass per cascade that reuses every module's
// depth() (PassKind::Shadow) with the frame set's uniforms swapped for the cascade's.
#include <vulkan/vulkan.h>

#include <array>
#include <memory>
#include <span>
#include <vector>

#include "engine/render_module.hpp"
#include "engine/resources.hpp"
#include "engine/shadow_cascades.hpp"
#include "shaders/shared/shadow_data.h"

namespace polis {

struct Device;

class ShadowMaps {
 public:
  // frame_set_layout: the frame set's layout (with the shadow bindings); frame_layout: a
  // pipeline layout of that set alone, for binding the cascades' sets.
  ShadowMaps(const Device& device, MemoryAllocator& allocator,
             VkDescriptorSetLayout frame_set_layout,
             std::span<const VkDescriptorSetLayoutBinding> frame_set_bindings,
             VkPipelineLayout frame_layout);
  ~ShadowMaps();
  ShadowMaps(const ShadowMaps&) = delete;
  ShadowMaps& operator=(const ShadowMaps&) = delete;

  // Before recording a frame (none in flight): (re)creates the map for map_size x map_size x
  // cascades when it changes; returns true when the frame set needs updateDescriptors(). With
  // shadows off a small map stays bound (colour shaders sample nothing when count is 0).
  // options.map_size resolved (shadowMapSize).
  bool ensure(const ShadowOptions& options);
  // Writes the shadow bindings (uniforms, map) into the frame set.
  void updateDescriptors(VkDescriptorSet frame_set) const;
  // Copies every binding but the uniforms from the frame set into the cascades' sets, after the
  // frame set's last update: drivers may read every descriptor of a bound set (lavapipe does).
  void copyFrameBindings(VkDescriptorSet frame_set) const;

  // The map for the frame graph: every cascade's layer. ensure() returning true means a new
  // image (or the first).
  VkImage image() const { return image_; }
  VkImageSubresourceRange range() const;

  // Writes this frame's ShadowUniforms and, when cascades.count > 0, records one depth pass per
  // cascade: every module's depth() into its layer (the frame graph puts the image in depth
  // attachment layout before and in the sampled layout for the colour pass). Outside
  // rendering; binds descriptor set 0, which the caller rebinds afterwards.
  // softness: 0 clear sky .. 1 overcast (wider filter). cull_casters: modules skip pieces
  // wholly outside a cascade's box (PassContext::casters).
  void record(VkCommandBuffer command_buffer,
              std::span<const std::unique_ptr<RenderModule>> modules,
              const gpu::FrameUniforms& frame, const ShadowCascades& cascades, float softness,
              bool cull_casters);

 private:
  void destroyMap();

  const Device& device_;
  MemoryAllocator& allocator_;
  VkPipelineLayout frame_layout_;
  std::vector<VkDescriptorSetLayoutBinding> frame_set_bindings_;
  VkSampler sampler_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  Buffer uniforms_;  // gpu::ShadowUniforms, host-written before each submit
  // Per cascade: a copy of the frame uniforms with the cascade's view_proj, and a frame set
  // pointing at it (only binding 0 is read by depth-only pipelines).
  std::array<Buffer, kMaxShadowCascades> cascade_uniforms_;
  std::array<VkDescriptorSet, kMaxShadowCascades> cascade_sets_{};

  VkImage image_ = VK_NULL_HANDLE;
  Allocation memory_;
  VkImageView array_view_ = VK_NULL_HANDLE;  // all layers, for sampling
  std::vector<VkImageView> layer_views_;     // one per cascade, for rendering
  uint32_t size_ = 0, layers_ = 0;
};

}  // namespace polis
