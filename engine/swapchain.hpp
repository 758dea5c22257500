#pragma once
// A swapchain on a window's surface: the optional sink beside offscreen readback. The engine
// never creates surfaces (that is the window system's job, e.g. glfwCreateWindowSurface); it
// only needs a device created with DeviceOptions::window_extensions.
#include <vulkan/vulkan.h>

#include <vector>

#include "engine/device.hpp"

namespace polis {

struct Swapchain {
  VkSwapchainKHR swapchain = VK_NULL_HANDLE;
  VkSurfaceFormatKHR format{};  // an sRGB format when the surface offers one
  VkExtent2D extent{};
  uint32_t min_image_count = 0;
  std::vector<VkImage> images;
  std::vector<VkImageView> views;
  bool readable = false;  // images also allow TRANSFER_SRC (screenshots from the swapchain)
};

// True when the device's queue can present to `surface`.
bool canPresent(const Device& device, VkSurfaceKHR surface);

// Images usable as COLOR_ATTACHMENT and TRANSFER_DST (the blit target), TRANSFER_SRC where the
// surface allows it. FIFO presentation (always supported; paces a viewer to the display).
// `wanted` is clamped to what the surface allows; a surface whose current extent is 0x0
// (minimised) gives extent {0, 0} and no swapchain: the caller waits and retries. `old` is
// handed to the driver for reuse and must be destroyed by the caller afterwards. Aborts with a
// message when the surface offers no format that can be blitted to.
Swapchain createSwapchain(const Device& device, VkSurfaceKHR surface, VkExtent2D wanted,
                          VkSwapchainKHR old = VK_NULL_HANDLE);
void destroySwapchain(VkDevice device, Swapchain& swapchain);

}  // namespace polis
