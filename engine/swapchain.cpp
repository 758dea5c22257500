#include "engine/swapchain.hpp"

#include <algorithm>

#include "engine/resources.hpp"
#include "engine/vk_check.hpp"

namespace polis {
namespace {

bool blitTarget(VkPhysicalDevice physical, VkFormat format) {
  VkFormatProperties properties;
  vkGetPhysicalDeviceFormatProperties(physical, format, &properties);
  const VkFormatFeatureFlags needed =
      VK_FORMAT_FEATURE_BLIT_DST_BIT | VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT;
  return (properties.optimalTilingFeatures & needed) == needed;
}

// sRGB first: the offscreen target is sRGB, and a blit between two sRGB formats keeps the
// encoded bytes, so the window shows exactly what polis render writes. A UNORM surface would
// show the same bytes only if they were copied raw, which a blit does not do.
VkSurfaceFormatKHR chooseFormat(VkPhysicalDevice physical, VkSurfaceKHR surface) {
  uint32_t count = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(physical, surface, &count, nullptr));
  std::vector<VkSurfaceFormatKHR> formats(count);
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(physical, surface, &count, formats.data()));
  for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB})
    for (const VkSurfaceFormatKHR& f : formats)
      if (f.format == wanted && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR &&
          blitTarget(physical, f.format))
        return f;
  for (const VkSurfaceFormatKHR& f : formats)
    if (blitTarget(physical, f.format)) return f;
  ENGINE_FATAL("the window surface offers no format the offscreen image can be blitted to");
}

}  // namespace

bool canPresent(const Device& device, VkSurfaceKHR surface) {
  VkBool32 supported = VK_FALSE;
  VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(device.physical, device.queue_family, surface,
                                                &supported));
  return supported == VK_TRUE;
}

Swapchain createSwapchain(const Device& device, VkSurfaceKHR surface, VkExtent2D wanted,
                          VkSwapchainKHR old) {
  VkSurfaceCapabilitiesKHR caps;
  VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device.physical, surface, &caps));
  Swapchain result;
  // 0xFFFFFFFF: the surface takes its size from the swapchain (Wayland).
  if (caps.currentExtent.width != UINT32_MAX) {
    result.extent = caps.currentExtent;
  } else {
    result.extent.width =
        std::clamp(wanted.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    result.extent.height =
        std::clamp(wanted.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  if (result.extent.width == 0 || result.extent.height == 0) return result;
  ENGINE_REQUIRE(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                 "swapchain images cannot be blitted to (no TRANSFER_DST usage)");

  result.format = chooseFormat(device.physical, surface);
  // One more than the minimum, so acquiring never waits for the presentation engine to let go.
  result.min_image_count = caps.minImageCount + 1;
  if (caps.maxImageCount > 0)
    result.min_image_count = std::min(result.min_image_count, caps.maxImageCount);
  result.readable = caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT;

  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = surface;
  info.minImageCount = result.min_image_count;
  info.imageFormat = result.format.format;
  info.imageColorSpace = result.format.colorSpace;
  info.imageExtent = result.extent;
  info.imageArrayLayers = 1;
  info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                    (result.readable ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0);
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = (caps.supportedTransforms & VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR)
                          ? VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR
                          : caps.currentTransform;
  info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  for (VkCompositeAlphaFlagBitsKHR alpha :
       {VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR, VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR,
        VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR, VK_COMPOSITE_ALPHA_POST_MULTIPLIED_BIT_KHR})
    if (caps.supportedCompositeAlpha & alpha) {
      info.compositeAlpha = alpha;
      break;
    }
  info.presentMode = VK_PRESENT_MODE_FIFO_KHR;
  info.clipped = VK_TRUE;
  info.oldSwapchain = old;
  VK_CHECK(vkCreateSwapchainKHR(device.device, &info, nullptr, &result.swapchain));

  uint32_t count = 0;
  VK_CHECK(vkGetSwapchainImagesKHR(device.device, result.swapchain, &count, nullptr));
  result.images.resize(count);
  VK_CHECK(vkGetSwapchainImagesKHR(device.device, result.swapchain, &count, result.images.data()));
  for (VkImage image : result.images) {
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = image;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = result.format.format;
    view.subresourceRange = wholeImage(VK_IMAGE_ASPECT_COLOR_BIT);
    VkImageView handle = VK_NULL_HANDLE;
    VK_CHECK(vkCreateImageView(device.device, &view, nullptr, &handle));
    result.views.push_back(handle);
  }
  return result;
}

void destroySwapchain(VkDevice device, Swapchain& swapchain) {
  for (VkImageView view : swapchain.views) vkDestroyImageView(device, view, nullptr);
  if (swapchain.swapchain) vkDestroySwapchainKHR(device, swapchain.swapchain, nullptr);
  swapchain = {};
}

}  // namespace polis
