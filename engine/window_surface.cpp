#include "engine/window_surface.hpp"

#include <cstring>
#include <utility>

#include "engine/barriers.hpp"
#include "engine/one_shot.hpp"
#include "engine/render_targets.hpp"
#include "engine/vk_check.hpp"
#include "engine/vulkan_context.hpp"

namespace polis {
namespace {

VkImageMemoryBarrier2 colorBarrier(VkImage image, VkImageLayout old_layout,
                                   VkImageLayout new_layout, VkPipelineStageFlags2 src_stage,
                                   VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stage,
                                   VkAccessFlags2 dst_access) {
  return imageBarrier(image, wholeImage(VK_IMAGE_ASPECT_COLOR_BIT), old_layout, new_layout,
                      src_stage, src_access, dst_stage, dst_access);
}

void recordBarriers(VkCommandBuffer command_buffer, const VkImageMemoryBarrier2* barriers,
                    uint32_t count) {
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.imageMemoryBarrierCount = count;
  dependency.pImageMemoryBarriers = barriers;
  vkCmdPipelineBarrier2(command_buffer, &dependency);
}

// Loads what the blit wrote and keeps the attachment layout; barriers outside do the rest.
VkRenderPass createOverlayPass(VkDevice device, VkFormat format) {
  VkAttachmentDescription attachment{};
  attachment.format = format;
  attachment.samples = VK_SAMPLE_COUNT_1_BIT;
  attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  attachment.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  attachment.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  attachment.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  attachment.finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  const VkAttachmentReference reference{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &reference;
  const VkAccessFlags access =
      VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  const VkSubpassDependency dependencies[] = {
      {VK_SUBPASS_EXTERNAL, 0, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
       VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, access,
       0},
      {0, VK_SUBPASS_EXTERNAL, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
       VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, access,
       0},
  };
  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = 1;
  info.pAttachments = &attachment;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  info.dependencyCount = 2;
  info.pDependencies = dependencies;
  VkRenderPass pass = VK_NULL_HANDLE;
  VK_CHECK(vkCreateRenderPass(device, &info, nullptr, &pass));
  return pass;
}

VkSemaphore createSemaphore(VkDevice device) {
  VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore semaphore = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSemaphore(device, &info, nullptr, &semaphore));
  return semaphore;
}

// The swapchain's texel order into RGBA; false for formats other than 8-bit RGBA/BGRA.
bool toRgba(VkFormat format, const uint8_t* texels, size_t pixels, std::vector<uint8_t>& rgba) {
  const bool bgra = format == VK_FORMAT_B8G8R8A8_SRGB || format == VK_FORMAT_B8G8R8A8_UNORM;
  const bool same = format == VK_FORMAT_R8G8B8A8_SRGB || format == VK_FORMAT_R8G8B8A8_UNORM;
  if (!bgra && !same) return false;
  rgba.assign(texels, texels + pixels * 4);
  if (bgra)
    for (size_t i = 0; i < pixels; ++i) std::swap(rgba[i * 4], rgba[i * 4 + 2]);
  return true;
}

}  // namespace

WindowSurface::WindowSurface(VulkanContext& context, VkSurfaceKHR surface, VkExtent2D extent)
    : context_(context), surface_(surface) {
  const Device& device = context_.device;
  ENGINE_REQUIRE(canPresent(device, surface_),
                 "the Vulkan device's queue cannot present to this window (try --gpu NAME)");
  VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool.queueFamilyIndex = device.queue_family;
  VK_CHECK(vkCreateCommandPool(device.device, &pool, nullptr, &command_pool_));
  VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocate.commandPool = command_pool_;
  allocate.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  allocate.commandBufferCount = 1;
  VK_CHECK(vkAllocateCommandBuffers(device.device, &allocate, &command_buffer_));
  VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VK_CHECK(vkCreateFence(device.device, &fence, nullptr, &fence_));
  acquired_ = createSemaphore(device.device);
  recreate(extent);
}

WindowSurface::~WindowSurface() {
  VkDevice device = context_.device.device;
  waitIdle();
  VK_CHECK(vkDeviceWaitIdle(device));  // presentation may still read rendered_ semaphores
  destroyFramebuffers();
  for (VkSemaphore s : rendered_) vkDestroySemaphore(device, s, nullptr);
  destroySwapchain(device, swapchain_);
  if (overlay_pass_) vkDestroyRenderPass(device, overlay_pass_, nullptr);
  if (readback_.buffer) destroyBuffer(context_.allocator, readback_);
  vkDestroySemaphore(device, acquired_, nullptr);
  vkDestroyFence(device, fence_, nullptr);
  vkDestroyCommandPool(device, command_pool_, nullptr);
  vkDestroySurfaceKHR(context_.instance.instance, surface_, nullptr);
}

void WindowSurface::waitIdle() {
  if (!in_flight_) return;
  VkDevice device = context_.device.device;
  VK_CHECK(vkWaitForFences(device, 1, &fence_, VK_TRUE, UINT64_MAX));
  VK_CHECK(vkResetFences(device, 1, &fence_));
  in_flight_ = false;
}

void WindowSurface::destroyFramebuffers() {
  for (VkFramebuffer f : framebuffers_) vkDestroyFramebuffer(context_.device.device, f, nullptr);
  framebuffers_.clear();
}

void WindowSurface::recreate(VkExtent2D extent) {
  VkDevice device = context_.device.device;
  waitIdle();
  // Resizes are rare; the old images may still be read by the presentation engine.
  VK_CHECK(vkDeviceWaitIdle(device));
  destroyFramebuffers();
  Swapchain old = swapchain_;
  swapchain_ = createSwapchain(context_.device, surface_, extent, old.swapchain);
  destroySwapchain(device, old);
  stale_ = false;
  if (!swapchain_.swapchain) return;  // minimised
  if (!overlay_pass_) overlay_pass_ = createOverlayPass(device, swapchain_.format.format);
  for (VkImageView view : swapchain_.views) {
    VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    info.renderPass = overlay_pass_;
    info.attachmentCount = 1;
    info.pAttachments = &view;
    info.width = swapchain_.extent.width;
    info.height = swapchain_.extent.height;
    info.layers = 1;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    VK_CHECK(vkCreateFramebuffer(device, &info, nullptr, &framebuffer));
    framebuffers_.push_back(framebuffer);
  }
  while (rendered_.size() < swapchain_.images.size()) rendered_.push_back(createSemaphore(device));
}

void WindowSurface::submitOnce(const std::function<void(VkCommandBuffer)>& record) {
  waitIdle();
  VK_CHECK(vkResetCommandBuffer(command_buffer_, 0));
  recordAndSubmit(context_.device.queue, command_buffer_, fence_, record);
  in_flight_ = true;
  waitIdle();
}

void WindowSurface::record(VkCommandBuffer cb, uint32_t image_index,
                           const PresentRequest& request) {
  const RenderTargets& source = *request.source;
  VkImage image = swapchain_.images[image_index];
  constexpr VkPipelineStageFlags2 kBlit = VK_PIPELINE_STAGE_2_BLIT_BIT;
  constexpr VkPipelineStageFlags2 kAttachment = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  constexpr VkAccessFlags2 kAttachmentAccess =
      VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
  // The frame pipeline left its colour in TRANSFER_SRC, made visible to COPY only (its
  // readback); the blit reads at BLIT. COPY in the first scope chains to that transition. The
  // swapchain image's old contents are not needed; the acquire semaphore is waited on at BLIT,
  // which this barrier's first scope includes.
  const VkImageMemoryBarrier2 before[] = {
      colorBarrier(source.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                   VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kAttachment | VK_PIPELINE_STAGE_2_COPY_BIT,
                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, kBlit, VK_ACCESS_2_TRANSFER_READ_BIT),
      colorBarrier(image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kBlit, 0,
                   kBlit, VK_ACCESS_2_TRANSFER_WRITE_BIT),
  };
  recordBarriers(cb, before, 2);

  VkImageBlit region{};
  region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.srcOffsets[1] = {int32_t(source.extent.width), int32_t(source.extent.height), 1};
  region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.dstOffsets[1] = {int32_t(swapchain_.extent.width), int32_t(swapchain_.extent.height), 1};
  // NEAREST at equal sizes copies texels exactly; a resize in progress shows for one frame.
  vkCmdBlitImage(cb, source.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region, VK_FILTER_NEAREST);

  // The next frame's first barrier on the offscreen target waits for COPY only: chain to it.
  const VkImageMemoryBarrier2 after_blit[] = {
      colorBarrier(source.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                   VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kBlit, 0, VK_PIPELINE_STAGE_2_COPY_BIT, 0),
      colorBarrier(image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kBlit, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                   kAttachment, kAttachmentAccess),
  };
  recordBarriers(cb, after_blit, 2);

  VkRenderPassBeginInfo pass{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  pass.renderPass = overlay_pass_;
  pass.framebuffer = framebuffers_[image_index];
  pass.renderArea = {{0, 0}, swapchain_.extent};
  vkCmdBeginRenderPass(cb, &pass, VK_SUBPASS_CONTENTS_INLINE);
  if (request.overlay) request.overlay(cb);
  vkCmdEndRenderPass(cb);

  if (!request.read_back) {
    const VkImageMemoryBarrier2 to_present = colorBarrier(
        image, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
        kAttachment, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_NONE, 0);
    recordBarriers(cb, &to_present, 1);
    return;
  }
  const VkImageMemoryBarrier2 to_copy = colorBarrier(
      image, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
      kAttachment, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
      VK_ACCESS_2_TRANSFER_READ_BIT);
  recordBarriers(cb, &to_copy, 1);
  VkBufferImageCopy copy{};
  copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  copy.imageExtent = {swapchain_.extent.width, swapchain_.extent.height, 1};
  vkCmdCopyImageToBuffer(cb, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.buffer, 1,
                         &copy);
  recordMemoryDependency(cb, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  const VkImageMemoryBarrier2 to_present =
      colorBarrier(image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                   VK_PIPELINE_STAGE_2_COPY_BIT, 0, VK_PIPELINE_STAGE_2_NONE, 0);
  recordBarriers(cb, &to_present, 1);
}

PresentResult WindowSurface::present(const PresentRequest& request) {
  ENGINE_REQUIRE(request.source && request.source->color.image,
                 "present() needs the targets of a finished render()");
  PresentResult result;
  VkDevice device = context_.device.device;
  waitIdle();
  const VkExtent2D wanted = request.window_extent;
  if (wanted.width == 0 || wanted.height == 0) return result;  // minimised
  if (stale_ || !swapchain_.swapchain || wanted.width != swapchain_.extent.width ||
      wanted.height != swapchain_.extent.height)
    recreate(wanted);
  if (!swapchain_.swapchain) return result;

  uint32_t image_index = 0;
  const VkResult acquired = vkAcquireNextImageKHR(device, swapchain_.swapchain, UINT64_MAX,
                                                  acquired_, VK_NULL_HANDLE, &image_index);
  if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
    stale_ = true;
    return result;
  }
  if (acquired == VK_SUBOPTIMAL_KHR)
    stale_ = true;  // the image is acquired and its semaphore signalled: use it, recreate after
  else
    VK_CHECK(acquired);

  const bool read_back = request.read_back && swapchain_.readable;
  const VkDeviceSize bytes = VkDeviceSize(swapchain_.extent.width) * swapchain_.extent.height * 4;
  if (read_back && readback_.size < bytes) {
    if (readback_.buffer) destroyBuffer(context_.allocator, readback_);
    const MemoryKindScope kind(context_.allocator, MemoryKind::Targets);
    readback_ = createBuffer(context_.allocator, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                             MemoryUsage::Readback);
  }
  PresentRequest effective = request;
  effective.read_back = read_back;

  VK_CHECK(vkResetCommandBuffer(command_buffer_, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(command_buffer_, &begin));
  record(command_buffer_, image_index, effective);
  VK_CHECK(vkEndCommandBuffer(command_buffer_));

  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = acquired_;
  wait.stageMask = VK_PIPELINE_STAGE_2_BLIT_BIT;
  VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signal.semaphore = rendered_[image_index];
  signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkCommandBufferSubmitInfo command{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  command.commandBuffer = command_buffer_;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.waitSemaphoreInfoCount = 1;
  submit.pWaitSemaphoreInfos = &wait;
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &command;
  submit.signalSemaphoreInfoCount = 1;
  submit.pSignalSemaphoreInfos = &signal;
  VK_CHECK(vkQueueSubmit2(context_.device.queue, 1, &submit, fence_));
  in_flight_ = true;

  VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  present.waitSemaphoreCount = 1;
  present.pWaitSemaphores = &rendered_[image_index];
  present.swapchainCount = 1;
  present.pSwapchains = &swapchain_.swapchain;
  present.pImageIndices = &image_index;
  const VkResult presented = vkQueuePresentKHR(context_.device.queue, &present);
  if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR)
    stale_ = true;
  else
    VK_CHECK(presented);
  // The image went to the queue either way (out of date only says the next acquire may fail).
  result.presented = true;
  if (read_back) {
    waitIdle();
    result.width = swapchain_.extent.width;
    result.height = swapchain_.extent.height;
    if (!toRgba(swapchain_.format.format, static_cast<const uint8_t*>(readback_.data),
                size_t(result.width) * result.height, result.rgba))
      result.width = result.height = 0;
  }
  return result;
}

}  // namespace polis
