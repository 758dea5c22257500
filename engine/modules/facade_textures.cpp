#include "engine/modules/facade_textures.hpp"

#include <cstring>

#include "engine/barriers.hpp"
#include "engine/device.hpp"
#include "engine/one_shot.hpp"
#include "engine/pipeline.hpp"
#include "engine/vk_check.hpp"
#include "engine/input/detail_mesh.hpp"

namespace polis {
namespace {

constexpr VkFormat kBakeFormat = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkFormat kBakeDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr uint32_t kLayers = gpu::kDetailMaxAssets;

struct ImageRange {
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
  uint32_t mip = 0, mips = VK_REMAINING_MIP_LEVELS;
  uint32_t layer = 0, layers = VK_REMAINING_ARRAY_LAYERS;
};

void transition(VkCommandBuffer cb, VkImage image, ImageRange range, VkImageLayout from,
                VkImageLayout to, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access) {
  recordImageBarrier(cb, imageBarrier(image, {range.aspect, range.mip, range.mips, range.layer,
                                              range.layers},
                                       from, to, src_stage, src_access, dst_stage, dst_access));
}

}  // namespace

template <typename Record>
void FacadeTextures::submitAndWait(Record&& record) {
  VkDevice device = gpu_.device.device;
  VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocate.commandPool = pool_;
  allocate.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  allocate.commandBufferCount = 1;
  VkCommandBuffer cb = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateCommandBuffers(device, &allocate, &cb));
  VK_CHECK(vkResetFences(device, 1, &fence_));
  recordAndSubmit(gpu_.device.queue, cb, fence_, record);
  VK_CHECK(vkWaitForFences(device, 1, &fence_, VK_TRUE, UINT64_MAX));
  vkFreeCommandBuffers(device, pool_, 1, &cb);
}

FacadeTextures::FacadeTextures(GpuContext& gpu) : gpu_(gpu) {
  VkDevice device = gpu.device.device;
  VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
  pool.queueFamilyIndex = gpu.device.queue_family;
  VK_CHECK(vkCreateCommandPool(device, &pool, nullptr, &pool_));
  VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VK_CHECK(vkCreateFence(device, &fence, nullptr, &fence_));

  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = kBakeFormat;
  info.extent = {gpu::kDetailBakeSize, gpu::kDetailBakeSize, 1};
  info.mipLevels = gpu::kDetailBakeMips;
  info.arrayLayers = kLayers;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
               VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  VK_CHECK(vkCreateImage(device, &info, nullptr, &bake_));
  VkMemoryRequirements requirements;
  vkGetImageMemoryRequirements(device, bake_, &requirements);
  bake_memory_ = allocateMemory(gpu.allocator, requirements, MemoryUsage::DeviceLocal,
                                ResourceKind::Optimal);
  VK_CHECK(vkBindImageMemory(device, bake_, bake_memory_.memory, bake_memory_.offset));
  VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view.image = bake_;
  view.viewType = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
  view.format = kBakeFormat;
  view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, gpu::kDetailBakeMips, 0, kLayers};
  VK_CHECK(vkCreateImageView(device, &view, nullptr, &bake_view_));
  bake_depth_ = createImage2D(gpu.allocator, {gpu::kDetailBakeSize, gpu::kDetailBakeSize},
                              kBakeDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                              VK_IMAGE_ASPECT_DEPTH_BIT);

  submitAndWait([&](VkCommandBuffer cb) {
    // No asset yet: no coverage anywhere.
    transition(cb, bake_, {}, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
               VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_CLEAR_BIT,
               VK_ACCESS_2_TRANSFER_WRITE_BIT);
    const VkClearColorValue zero{};
    const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, gpu::kDetailBakeMips, 0, kLayers};
    vkCmdClearColorImage(cb, bake_, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1, &all);
    transition(cb, bake_, {}, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT,
               VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
               VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  });

  VkSamplerCreateInfo sampler{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  sampler.magFilter = sampler.minFilter = VK_FILTER_LINEAR;
  sampler.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
  sampler.addressModeU = sampler.addressModeV = sampler.addressModeW =
      VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  sampler.maxLod = VK_LOD_CLAMP_NONE;
  VK_CHECK(vkCreateSampler(device, &sampler, nullptr, &sampler_));
  createBakePipeline();
  // No sign atlas yet: one transparent texel, so signs show nothing until the scene gives one.
  setIcons(ImageRgba8{1, 1, {255, 255, 255, 0}});
}

void FacadeTextures::setIcons(const ImageRgba8& atlas) {
  // Callers replace the atlas between frames only, when no frame samples the old one.
  destroyImage(gpu_.allocator, icons_);
  icons_ = createImage2D(gpu_.allocator, {atlas.width, atlas.height}, VK_FORMAT_R8G8B8A8_UNORM,
                         VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                         VK_IMAGE_ASPECT_COLOR_BIT);
  Buffer upload = createBuffer(gpu_.allocator, atlas.rgba.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                               MemoryUsage::Upload);
  std::memcpy(upload.data, atlas.rgba.data(), atlas.rgba.size());
  submitAndWait([&](VkCommandBuffer cb) {
    transition(cb, icons_.image, {}, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
               VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_COPY_BIT,
               VK_ACCESS_2_TRANSFER_WRITE_BIT);
    VkBufferImageCopy copy{};
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.imageExtent = {atlas.width, atlas.height, 1};
    vkCmdCopyBufferToImage(cb, upload.buffer, icons_.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           1, &copy);
    transition(cb, icons_.image, {}, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
               VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
               VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  });
  destroyBuffer(gpu_.allocator, upload);
}

FacadeTextures::~FacadeTextures() {
  VkDevice device = gpu_.device.device;
  vkDestroyPipeline(device, bake_pipeline_, nullptr);
  vkDestroyPipelineLayout(device, bake_layout_, nullptr);
  vkDestroySampler(device, sampler_, nullptr);
  vkDestroyImageView(device, bake_view_, nullptr);
  vkDestroyImage(device, bake_, nullptr);
  freeMemory(gpu_.allocator, bake_memory_);
  destroyImage(gpu_.allocator, bake_depth_);
  destroyImage(gpu_.allocator, icons_);
  vkDestroyFence(device, fence_, nullptr);
  vkDestroyCommandPool(device, pool_, nullptr);
}

void FacadeTextures::createBakePipeline() {
  VkDevice device = gpu_.device.device;
  VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  VK_CHECK(vkCreatePipelineLayout(device, &layout, nullptr, &bake_layout_));
  GraphicsPipelineDesc desc;
  desc.vertex = createShaderModule(device, "facade_bake.vert");
  desc.fragment = createShaderModule(device, "facade_bake.frag");
  desc.layout = bake_layout_;
  desc.vertex_input.bindings = {{0, sizeof(DetailVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  desc.vertex_input.attributes = {
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(DetailVertex, position)},
      {1, 0, VK_FORMAT_R32_UINT, offsetof(DetailVertex, material)}};
  // Seen from the front every face counts: the depth test keeps the one furthest out.
  desc.cull_mode = VK_CULL_MODE_NONE;
  desc.color_format = kBakeFormat;
  desc.depth_format = kBakeDepthFormat;
  desc.depth_compare = VK_COMPARE_OP_GREATER;
  bake_pipeline_ = createGraphicsPipeline(device, desc);
  vkDestroyShaderModule(device, desc.vertex, nullptr);
  vkDestroyShaderModule(device, desc.fragment, nullptr);
}

void FacadeTextures::bake(VkBuffer vertices, VkBuffer indices,
                          std::span<const gpu::DetailAssetDraw> draws) {
  VkDevice device = gpu_.device.device;
  std::vector<VkImageView> layer_views(kLayers);
  for (uint32_t layer = 0; layer < kLayers; ++layer) {
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = bake_;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = kBakeFormat;
    view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, layer, 1};
    VK_CHECK(vkCreateImageView(device, &view, nullptr, &layer_views[layer]));
  }
  const uint32_t size = gpu::kDetailBakeSize;
  submitAndWait([&](VkCommandBuffer cb) {
    transition(cb, bake_, {.mips = 1}, VK_IMAGE_LAYOUT_UNDEFINED,
               VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0,
               VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
               VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    const VkViewport viewport{0, 0, float(size), float(size), 0, 1};
    const VkRect2D scissor{{0, 0}, {size, size}};
    for (uint32_t layer = 0; layer < kLayers; ++layer) {
      // Each layer reuses the one depth image: the last layer's tests finish first.
      transition(cb, bake_depth_.image, {.aspect = VK_IMAGE_ASPECT_DEPTH_BIT},
                 VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                 VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
      VkRenderingAttachmentInfo colour{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
      colour.imageView = layer_views[layer];
      colour.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
      colour.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
      colour.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
      VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
      depth.imageView = bake_depth_.view;
      depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
      depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
      depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
      VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
      rendering.renderArea = scissor;
      rendering.layerCount = 1;
      rendering.colorAttachmentCount = 1;
      rendering.pColorAttachments = &colour;
      rendering.pDepthAttachment = &depth;
      vkCmdBeginRendering(cb, &rendering);
      const gpu::DetailAssetDraw* draw = layer < draws.size() ? &draws[layer] : nullptr;
      if (layer > 0 && draw && draw->index_count > 0) {
        vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, bake_pipeline_);
        vkCmdSetViewport(cb, 0, 1, &viewport);
        vkCmdSetScissor(cb, 0, 1, &scissor);
        const VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cb, 0, 1, &vertices, &offset);
        vkCmdBindIndexBuffer(cb, indices, 0, VK_INDEX_TYPE_UINT32);
        vkCmdDrawIndexed(cb, draw->index_count, 1, draw->first_index,
                         int32_t(draw->vertex_offset), 0);
      }
      vkCmdEndRendering(cb);
    }
    // Mips by repeated halving, so a distant cell averages its coverage.
    transition(cb, bake_, {.mips = 1}, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
               VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
               VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT,
               VK_ACCESS_2_TRANSFER_READ_BIT);
    for (uint32_t mip = 1; mip < gpu::kDetailBakeMips; ++mip) {
      transition(cb, bake_, {.mip = mip, .mips = 1}, VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0,
                 VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
      VkImageBlit blit{};
      const int32_t from = int32_t(size >> (mip - 1)), to = int32_t(size >> mip);
      blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, mip - 1, 0, kLayers};
      blit.srcOffsets[1] = {from, from, 1};
      blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, mip, 0, kLayers};
      blit.dstOffsets[1] = {to, to, 1};
      vkCmdBlitImage(cb, bake_, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, bake_,
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
      transition(cb, bake_, {.mip = mip, .mips = 1}, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT,
                 VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT,
                 VK_ACCESS_2_TRANSFER_READ_BIT);
    }
    transition(cb, bake_, {}, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT,
               VK_ACCESS_2_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
               VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  });
  for (VkImageView view : layer_views) vkDestroyImageView(device, view, nullptr);
}

std::vector<uint8_t> FacadeTextures::readBake(uint32_t id) {
  const uint32_t size = gpu::kDetailBakeSize;
  Buffer readback = createBuffer(gpu_.allocator, VkDeviceSize(size) * size * 4,
                                 VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback);
  const ImageRange layer{.mip = 0, .mips = 1, .layer = id, .layers = 1};
  submitAndWait([&](VkCommandBuffer cb) {
    transition(cb, bake_, layer, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
               VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0,
               VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferImageCopy copy{};
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, id, 1};
    copy.imageExtent = {size, size, 1};
    vkCmdCopyImageToBuffer(cb, bake_, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer, 1,
                           &copy);
    transition(cb, bake_, layer, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, 0,
               VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  });
  std::vector<uint8_t> pixels(static_cast<const uint8_t*>(readback.data),
                              static_cast<const uint8_t*>(readback.data) + size * size * 4);
  destroyBuffer(gpu_.allocator, readback);
  return pixels;
}

}  // namespace polis
