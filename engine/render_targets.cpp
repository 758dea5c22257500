#include "engine/render_targets.hpp"

namespace polis {

RenderTargets createRenderTargets(MemoryAllocator& allocator, VkExtent2D extent) {
  RenderTargets targets;
  targets.extent = extent;
  try {
    targets.color =
        createImage2D(allocator, extent, kColorFormat,
                      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                      VK_IMAGE_ASPECT_COLOR_BIT);
    targets.depth =
        createImage2D(allocator, extent, kDepthFormat,
                      VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                      VK_IMAGE_ASPECT_DEPTH_BIT);
    const VkDeviceSize pixels = VkDeviceSize(extent.width) * extent.height;
    targets.color_readback =
        createBuffer(allocator, pixels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback);
    targets.depth_readback = createBuffer(allocator, pixels * sizeof(float),
                                          VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback);
  } catch (const GpuMemoryExhausted&) {
    destroyRenderTargets(allocator, targets);
    throw;
  }
  return targets;
}

void destroyRenderTargets(MemoryAllocator& allocator, RenderTargets& targets) {
  destroyImage(allocator, targets.color);
  destroyImage(allocator, targets.depth);
  destroyBuffer(allocator, targets.color_readback);
  destroyBuffer(allocator, targets.depth_readback);
  targets = {};
}

void recordReadback(VkCommandBuffer command_buffer, const RenderTargets& targets) {
  VkBufferImageCopy region{};
  region.imageExtent = {targets.extent.width, targets.extent.height, 1};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  vkCmdCopyImageToBuffer(command_buffer, targets.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         targets.color_readback.buffer, 1, &region);
  region.imageSubresource.aspectMask = VK_IMAGE_ASPECT_DEPTH_BIT;
  vkCmdCopyImageToBuffer(command_buffer, targets.depth.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         targets.depth_readback.buffer, 1, &region);
}

}  // namespace polis
