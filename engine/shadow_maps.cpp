#include "engine/shadow_maps.hpp"

#include "engine/frustum.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>

#include "engine/device.hpp"
#include "engine/shader_reflection.hpp"
#include "engine/render_targets.hpp"
#include "engine/vk_check.hpp"
#include "shaders/shared/shadow_data.h"

namespace polis {
namespace {

static_assert(sizeof(gpu::ShadowUniforms) == 336, "ShadowUniforms: std140 size changed");
static_assert(offsetof(gpu::ShadowUniforms, split_near) == 256);
static_assert(offsetof(gpu::ShadowUniforms, params) == 320);

// Off: the smallest map that keeps binding 6 valid.
constexpr uint32_t kIdleMapSize = 64;
constexpr uint32_t kMaxMapSize = 8192;

VkImageSubresourceRange layers(uint32_t first, uint32_t count) {
  return {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, first, count};
}

}  // namespace

ShadowMaps::ShadowMaps(const Device& device, MemoryAllocator& allocator,
                       VkDescriptorSetLayout frame_set_layout,
                       std::span<const VkDescriptorSetLayoutBinding> frame_set_bindings,
                       VkPipelineLayout frame_layout)
    : device_(device),
      allocator_(allocator),
      frame_layout_(frame_layout),
      frame_set_bindings_(frame_set_bindings.begin(), frame_set_bindings.end()) {
  VkDevice vk = device.device;
  // Bilinear comparison where the format allows it: each tap then filters 2x2 texels.
  VkFormatProperties format{};
  vkGetPhysicalDeviceFormatProperties(device.physical, kDepthFormat, &format);
  const bool linear =
      format.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  VkSamplerCreateInfo sampler{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  sampler.magFilter = sampler.minFilter = linear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST;
  sampler.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  sampler.addressModeU = sampler.addressModeV = sampler.addressModeW =
      VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
  sampler.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;  // depth 0: nothing cast
  sampler.compareEnable = VK_TRUE;
  sampler.compareOp = VK_COMPARE_OP_GREATER_OR_EQUAL;  // reversed depth: lit when nearer the sun
  sampler.maxLod = 0.0f;
  VK_CHECK(vkCreateSampler(vk, &sampler, nullptr, &sampler_));

  uniforms_ = createBuffer(allocator_, sizeof(gpu::ShadowUniforms),
                           VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUsage::Upload);
  std::memset(uniforms_.data, 0, sizeof(gpu::ShadowUniforms));
  for (Buffer& buffer : cascade_uniforms_)
    buffer = createBuffer(allocator_, sizeof(gpu::FrameUniforms),
                          VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUsage::Upload);

  // Each cascade's set is a frame set (its own uniforms, the rest copied from the frame's).
  DescriptorSets sets =
      allocateDescriptorSets(vk, frame_set_layout, frame_set_bindings, kMaxShadowCascades);
  pool_ = sets.pool;
  std::copy(sets.sets.begin(), sets.sets.end(), cascade_sets_.begin());
  for (uint32_t i = 0; i < kMaxShadowCascades; ++i)
    writeBufferDescriptor(vk, cascade_sets_[i], frame_set_bindings, gpu::kFrameUniformsBinding,
                          cascade_uniforms_[i].buffer, sizeof(gpu::FrameUniforms));
}

ShadowMaps::~ShadowMaps() {
  VkDevice vk = device_.device;
  destroyMap();
  for (Buffer& buffer : cascade_uniforms_) destroyBuffer(allocator_, buffer);
  destroyBuffer(allocator_, uniforms_);
  vkDestroyDescriptorPool(vk, pool_, nullptr);
  vkDestroySampler(vk, sampler_, nullptr);
}

void ShadowMaps::destroyMap() {
  VkDevice vk = device_.device;
  for (VkImageView view : layer_views_) vkDestroyImageView(vk, view, nullptr);
  layer_views_.clear();
  if (array_view_) vkDestroyImageView(vk, array_view_, nullptr);
  if (image_) vkDestroyImage(vk, image_, nullptr);
  if (memory_.memory) freeMemory(allocator_, memory_);
  array_view_ = VK_NULL_HANDLE;
  image_ = VK_NULL_HANDLE;
  memory_ = {};
  size_ = layers_ = 0;
}

bool ShadowMaps::ensure(const ShadowOptions& options) {
  uint32_t size = std::clamp(options.map_size, kIdleMapSize, kMaxMapSize);
  uint32_t count = std::clamp(options.cascades, 1u, kMaxShadowCascades);
  if (!options.enabled) {
    if (image_) return false;  // keep whatever map there is rather than churn memory
    size = kIdleMapSize;
    count = 1;
  }
  if (image_ && size == size_ && count == layers_) return false;
  destroyMap();  // no frame in flight between renders
  VkDevice vk = device_.device;
  const MemoryKindScope kind(allocator_, MemoryKind::Targets);
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = kDepthFormat;  // the modules' depth pipelines render to this format
  info.extent = {size, size, 1};
  info.mipLevels = 1;
  info.arrayLayers = count;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VK_CHECK(vkCreateImage(vk, &info, nullptr, &image_));
  VkMemoryRequirements requirements;
  vkGetImageMemoryRequirements(vk, image_, &requirements);
  memory_ =
      allocateMemory(allocator_, requirements, MemoryUsage::DeviceLocal, ResourceKind::Optimal);
  VK_CHECK(vkBindImageMemory(vk, image_, memory_.memory, memory_.offset));

  VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view.image = image_;
  view.viewType = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
  view.format = kDepthFormat;
  view.subresourceRange = layers(0, count);
  VK_CHECK(vkCreateImageView(vk, &view, nullptr, &array_view_));
  view.viewType = VK_IMAGE_VIEW_TYPE_2D;
  layer_views_.resize(count);
  for (uint32_t i = 0; i < count; ++i) {
    view.subresourceRange = layers(i, 1);
    VK_CHECK(vkCreateImageView(vk, &view, nullptr, &layer_views_[i]));
  }
  size_ = size;
  layers_ = count;
  return true;
}

void ShadowMaps::updateDescriptors(VkDescriptorSet frame_set) const {
  const VkDescriptorBufferInfo uniforms{uniforms_.buffer, 0, sizeof(gpu::ShadowUniforms)};
  const VkDescriptorImageInfo map{sampler_, array_view_, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkWriteDescriptorSet writes[2]{{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET},
                                 {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}};
  writes[0].dstSet = frame_set;
  writes[0].dstBinding = gpu::kShadowUniformsBinding;
  writes[0].descriptorCount = 1;
  writes[0].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  writes[0].pBufferInfo = &uniforms;
  writes[1].dstSet = frame_set;
  writes[1].dstBinding = gpu::kShadowMapBinding;
  writes[1].descriptorCount = 1;
  writes[1].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  writes[1].pImageInfo = &map;
  vkUpdateDescriptorSets(device_.device, 2, writes, 0, nullptr);
}

void ShadowMaps::copyFrameBindings(VkDescriptorSet frame_set) const {
  std::vector<VkCopyDescriptorSet> copies;
  for (VkDescriptorSet set : cascade_sets_)
    for (const VkDescriptorSetLayoutBinding& binding : frame_set_bindings_) {
      if (binding.binding == gpu::kFrameUniformsBinding) continue;  // the cascade's own
      VkCopyDescriptorSet copy{VK_STRUCTURE_TYPE_COPY_DESCRIPTOR_SET};
      copy.srcSet = frame_set;
      copy.srcBinding = copy.dstBinding = binding.binding;
      copy.dstSet = set;
      copy.descriptorCount = binding.descriptorCount;
      copies.push_back(copy);
    }
  vkUpdateDescriptorSets(device_.device, 0, nullptr, uint32_t(copies.size()), copies.data());
}

VkImageSubresourceRange ShadowMaps::range() const { return layers(0, layers_); }

void ShadowMaps::record(VkCommandBuffer command_buffer,
                        std::span<const std::unique_ptr<RenderModule>> modules,
                        const gpu::FrameUniforms& frame, const ShadowCascades& cascades,
                        float softness, bool cull_casters) {
  const uint32_t count = std::min(cascades.count, layers_);
  gpu::ShadowUniforms u{};
  for (uint32_t i = 0; i < count; ++i) {
    const ShadowCascade& c = cascades.cascades[i];
    u.cascade_view_proj[i] = c.view_proj;
    u.split_near[i] = float(c.near_m);
    u.split_far[i] = float(c.far_m);
    u.texel_m[i] = float(c.texel_m);
    u.depth_range_m[i] = float(c.depth_range_m);
  }
  // The filter widens under cloud: the sun is a larger, dimmer source (the environment
  // already dims it), so its penumbrae are wider.
  u.params = glm::vec4(float(count), float(kShadowBlendFraction),
                       1.0f + 2.0f * std::clamp(softness, 0.0f, 1.0f), 1.0f / float(size_));
  std::memcpy(uniforms_.data, &u, sizeof(u));

  if (count == 0) return;
  const VkExtent2D extent{size_, size_};
  for (uint32_t i = 0; i < count; ++i) {
    gpu::FrameUniforms cascade_frame = frame;
    cascade_frame.view_proj = cascades.cascades[i].view_proj;
    std::memcpy(cascade_uniforms_[i].data, &cascade_frame, sizeof(cascade_frame));

    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = layer_views_[i];
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    depth.clearValue.depthStencil = {kDepthClear, 0};
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, extent};
    rendering.layerCount = 1;
    rendering.pDepthAttachment = &depth;
    vkCmdBeginRendering(command_buffer, &rendering);
    const VkViewport viewport{0, 0, float(size_), float(size_), 0, 1};
    const VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(command_buffer, 0, 1, &viewport);
    vkCmdSetScissor(command_buffer, 0, 1, &scissor);
    vkCmdBindDescriptorSets(command_buffer, VK_PIPELINE_BIND_POINT_GRAPHICS, frame_layout_,
                            gpu::kFrameSet, 1, &cascade_sets_[i], 0, nullptr);
    PassContext pass{command_buffer, PassKind::Shadow};
    Frustum sides = frustumFromViewProjection(cascades.cascades[i].view_proj);
    sides.planes[4] = glm::dvec4(0, 0, 0, 1);  // casters up to the sun: no near plane
    if (cull_casters) pass.casters = &sides;
    for (const auto& module : modules)
      if (module->passes() & kPassShadow) module->depth(pass);
    vkCmdEndRendering(command_buffer);
  }
}

}  // namespace polis
