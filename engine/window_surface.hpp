#pragma once
// The window sink: shows the Renderer's offscreen colour target in a window. Each frame it
// acquires a swapchain image, blits the offscreen image into it (same size: the bytes as
// polis render writes them), runs an overlay render pass on it (ImGui), optionally copies it
// to the host (screenshots read what the window shows) and presents it. Out-of-date and
// resized swapchains are recreated; a minimised window (0x0) is skipped.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <vector>

#include "engine/resources.hpp"
#include "engine/swapchain.hpp"

namespace polis {

struct RenderTargets;
struct VulkanContext;

struct PresentRequest {
  // Colour in TRANSFER_SRC_OPTIMAL, as Renderer::renderTargets() is after render(). Scaled to
  // the swapchain's size when they differ (during a resize).
  const RenderTargets* source = nullptr;
  VkExtent2D window_extent{};  // the window's framebuffer size now, in pixels
  // Recorded inside the overlay pass (overlayPass(), one subpass, LOAD/STORE); may be empty.
  std::function<void(VkCommandBuffer)> overlay;
  bool read_back = false;  // copy the image to the host before presenting it
};

struct PresentResult {
  bool presented = false;  // false: out of date or minimised; render and present again
  // With read_back, when presented: the image as shown, RGBA8 sRGB-encoded, top row first.
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;
};

class WindowSurface {
 public:
  // Takes ownership of `surface`, created on context.instance for the window. The context's
  // device must have been created with DeviceOptions::window_extensions. Aborts with a message
  // when its queue cannot present to the surface.
  WindowSurface(VulkanContext& context, VkSurfaceKHR surface, VkExtent2D extent);
  ~WindowSurface();
  WindowSurface(const WindowSurface&) = delete;
  WindowSurface& operator=(const WindowSurface&) = delete;

  // The overlay pass stays valid for the surface's life (swapchain recreation keeps the format).
  VkRenderPass overlayPass() const { return overlay_pass_; }
  uint32_t minImageCount() const { return swapchain_.min_image_count; }
  uint32_t imageCount() const { return static_cast<uint32_t>(swapchain_.images.size()); }
  VkExtent2D extent() const { return swapchain_.extent; }

  // Start-up work on the queue (ImGui's font upload): records, submits and waits.
  void submitOnce(const std::function<void(VkCommandBuffer)>& record);

  // One frame. Waits for the previous one's GPU work first (one frame in flight), and with
  // read_back for this one's too.
  PresentResult present(const PresentRequest& request);

  // Host wait until nothing of this sink is in flight (before destroying what the overlay uses).
  void waitIdle();

 private:
  void recreate(VkExtent2D extent);
  void destroyFramebuffers();
  void record(VkCommandBuffer command_buffer, uint32_t image, const PresentRequest& request);

  VulkanContext& context_;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  Swapchain swapchain_;
  bool stale_ = false;  // suboptimal or out of date: recreate before the next acquire
  VkRenderPass overlay_pass_ = VK_NULL_HANDLE;
  std::vector<VkFramebuffer> framebuffers_;
  VkCommandPool command_pool_ = VK_NULL_HANDLE;
  VkCommandBuffer command_buffer_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  bool in_flight_ = false;
  VkSemaphore acquired_ = VK_NULL_HANDLE;
  // Per swapchain image: presentation of image i waits on rendered_[i]; it is free again once
  // image i is acquired again.
  std::vector<VkSemaphore> rendered_;
  Buffer readback_;
};

}  // namespace polis
