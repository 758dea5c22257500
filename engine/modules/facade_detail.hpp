#pragma once
// Detail meshes on facades, only where they may be visible (Krecklau et al. 2013). The grammar
// colour shader asks for one instance per visible cell whose terminal names an asset
// (deduplicated in a GPU hash set, bound as set 1 of the facade colour pipelines); after the
// colour pass a compute pass compacts the requests into one indirect instanced draw per asset;
// the detail pass draws them, depth first, then colour with depth EQUAL.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "engine/render_module.hpp"
#include "engine/shader_reflection.hpp"
#include "engine/modules/facade_textures.hpp"
#include "engine/resources.hpp"
#include "engine/input/detail_mesh.hpp"
#include "engine/input/image.hpp"

namespace polis {

class FacadeDetail {
 public:
  explicit FacadeDetail(GpuContext& gpu);
  ~FacadeDetail();
  FacadeDetail(const FacadeDetail&) = delete;
  FacadeDetail& operator=(const FacadeDetail&) = delete;

  // Set 1 of the facade colour pipelines (fragment stage: hash set and requests).
  VkDescriptorSetLayout colorSetLayout() const { return color_set_layout_; }
  std::span<const VkDescriptorSetLayoutBinding> colorBindings() const { return color_bindings_; }
  // assets[i] is asset id i + 1 (the grammar library's asset order); nullptr: absent. Uploads
  // through the staging ring. At most kDetailMaxAssets - 1 assets.
  void setAssets(std::span<const DetailMesh* const> assets);
  // The sign icon atlas the colour shaders sample. Waits for the GPU; between frames only.
  void setSignAtlas(const ImageRgba8& atlas);
  bool hasAssets() const { return asset_count_ > 0; }

  void clearRequests(VkCommandBuffer command_buffer);                 // before the colour pass
  void bindForColor(VkCommandBuffer command_buffer, VkPipelineLayout layout);
  void compact(VkCommandBuffer command_buffer);                       // after the colour pass
  void draw(VkCommandBuffer command_buffer);                          // in the detail pass
  // Instances the last rendered frame asked for (read back with the frame).
  uint32_t lastRequestCount() const;
  // The far LOD baked from asset `id` (facade_textures.hpp), mip 0 as RGBA8.
  std::vector<uint8_t> bakedAsset(uint32_t id) { return textures_->readBake(id); }

 private:
  void createPipelines();

  GpuContext& gpu_;
  std::unique_ptr<FacadeTextures> textures_;
  std::vector<VkDescriptorSetLayoutBinding> color_bindings_;  // set 1 of the facade shaders
  VkDescriptorSetLayout color_set_layout_ = VK_NULL_HANDLE;
  VkDescriptorSetLayout compact_set_layout_ = VK_NULL_HANDLE;
  VkPipelineLayout compact_layout_ = VK_NULL_HANDLE;
  VkPipeline compact_pipeline_ = VK_NULL_HANDLE;
  VkPipeline depth_pipeline_ = VK_NULL_HANDLE;
  VkPipeline color_pipeline_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;          // the colour set's
  VkDescriptorPool compact_pool_ = VK_NULL_HANDLE;  // the compaction's
  ShaderInterface compact_interface_;               // facade_detail_compact.comp, reflected
  VkDescriptorSet color_set_ = VK_NULL_HANDLE;
  VkDescriptorSet compact_set_ = VK_NULL_HANDLE;
  Buffer hash_, requests_, asset_draws_, commands_, counters_, instances_, readback_;
  Buffer vertices_, indices_;
  uint32_t asset_count_ = 0;  // draws for asset ids 1 .. asset_count_
};

}  // namespace polis
