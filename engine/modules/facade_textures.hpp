#pragma once
// Textures the facade colour shader samples (set 1 of its pipelines, beside the detail
// requests): the far LOD of every detail asset, baked at start-up by rendering the asset, and
// the sign icon atlas the scene gives (setIcons).
//
// Bake layout: one layer of kDetailBakeSize^2 texels per asset id, the asset seen from the
// front in asset space (x across the cell, y up it; row 0 is y = 1), its frontmost surface's
// material as coverage per group (shaders/shared/facade_detail.h kBake*), mip-mapped, so
// filtering a distant cell averages coverage instead of mixing material ids. Glass, wall
// linings and signs are left out: the flat pass shows those itself (recess relief, sky).
#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>
#include <vector>

#include "engine/input/image.hpp"
#include "engine/render_module.hpp"
#include "engine/resources.hpp"
#include "shaders/shared/facade_detail.h"

namespace polis {

class FacadeTextures {
 public:
  explicit FacadeTextures(GpuContext& gpu);  // an empty bake (no coverage), a transparent atlas
  ~FacadeTextures();
  FacadeTextures(const FacadeTextures&) = delete;
  FacadeTextures& operator=(const FacadeTextures&) = delete;

  // Renders draws[id] (id >= 1; index_count 0: none) from the asset buffers into layer id and
  // rebuilds the mips. Waits for the GPU: start-up and reloads only. The buffers' contents must
  // have reached the device.
  void bake(VkBuffer vertices, VkBuffer indices, std::span<const gpu::DetailAssetDraw> draws);

  // Replaces the sign icon atlas (RGBA8, straight alpha). Waits for the GPU; no frame may be
  // in flight. The colour set's descriptors must be written again afterwards.
  void setIcons(const ImageRgba8& atlas);

  VkImageView bakeView() const { return bake_view_; }
  VkImageView iconView() const { return icons_.view; }
  VkSampler sampler() const { return sampler_; }

  // Mip 0 of asset `id`'s layer, RGBA8 top row first (tests compare it with the mesh).
  std::vector<uint8_t> readBake(uint32_t id);

 private:
  template <typename Record>
  void submitAndWait(Record&& record);
  void createBakePipeline();

  GpuContext& gpu_;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  VkImage bake_ = VK_NULL_HANDLE;
  Allocation bake_memory_;
  VkImageView bake_view_ = VK_NULL_HANDLE;  // all layers and mips, for sampling
  Image bake_depth_;
  Image icons_;
  VkSampler sampler_ = VK_NULL_HANDLE;
  VkPipelineLayout bake_layout_ = VK_NULL_HANDLE;
  VkPipeline bake_pipeline_ = VK_NULL_HANDLE;
};

}  // namespace polis
