#include "engine/render_targets.hpp"

#include "engine/barriers.hpp"

namespace polis {
namespace {

constexpr VkPipelineStageFlags2 kDepthStages =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkAccessFlags2 kDepthAccess =
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;

}  // namespace

RenderTargets createRenderTargets(MemoryAllocator& allocator, VkExtent2D extent) {
  RenderTargets targets;
  targets.extent = extent;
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
  return targets;
}

void destroyRenderTargets(MemoryAllocator& allocator, RenderTargets& targets) {
  destroyImage(allocator, targets.color);
  destroyImage(allocator, targets.depth);
  destroyBuffer(allocator, targets.color_readback);
  destroyBuffer(allocator, targets.depth_readback);
  targets = {};
}

void recordTargetsForRendering(VkCommandBuffer command_buffer, const RenderTargets& targets) {
  // Write-after-read on the previous frame's copies needs only an execution dependency.
  const VkImageMemoryBarrier2 barriers[] = {
      imageBarrier(targets.color.image, wholeImage(VK_IMAGE_ASPECT_COLOR_BIT), VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, 0,
                   VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT),
      imageBarrier(targets.depth.image, wholeImage(VK_IMAGE_ASPECT_DEPTH_BIT), VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, 0,
                   kDepthStages, kDepthAccess),
  };
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.imageMemoryBarrierCount = 2;
  dependency.pImageMemoryBarriers = barriers;
  vkCmdPipelineBarrier2(command_buffer, &dependency);
}

void recordReadback(VkCommandBuffer command_buffer, const RenderTargets& targets) {
  const VkImageMemoryBarrier2 to_copy[] = {
      imageBarrier(targets.color.image, wholeImage(VK_IMAGE_ASPECT_COLOR_BIT),
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                   VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                   VK_ACCESS_2_TRANSFER_READ_BIT),
      imageBarrier(targets.depth.image, wholeImage(VK_IMAGE_ASPECT_DEPTH_BIT),
                   VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                   kDepthStages, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                   VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT),
  };
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.imageMemoryBarrierCount = 2;
  dependency.pImageMemoryBarriers = to_copy;
  vkCmdPipelineBarrier2(command_buffer, &dependency);

  VkBufferImageCopy region{};
  region.imageExtent = {targets.extent.width, targets.extent.height, 1};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  vkCmdCopyImageToBuffer(command_buffer, targets.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         targets.color_readback.buffer, 1, &region);
  region.imageSubresource.aspectMask = VK_IMAGE_ASPECT_DEPTH_BIT;
  vkCmdCopyImageToBuffer(command_buffer, targets.depth.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         targets.depth_readback.buffer, 1, &region);

  recordMemoryDependency(command_buffer, VK_PIPELINE_STAGE_2_COPY_BIT,
                         VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                         VK_ACCESS_2_HOST_READ_BIT);
}

}  // namespace polis
