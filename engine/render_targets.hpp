#pragma once
// Offscreen colour and depth targets plus host buffers they are copied into for readback.
#include <vulkan/vulkan.h>

#include "engine/resources.hpp"

namespace polis {

inline constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_SRGB;  // hardware encodes on store
inline constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;     // reversed-Z wants float depth
inline constexpr float kDepthClear = 0.0f;                         // reversed-Z: infinity

struct RenderTargets {
  VkExtent2D extent{};
  Image color;
  Image depth;
  Buffer color_readback;  // width * height RGBA8, top row first
  Buffer depth_readback;  // width * height float
};

RenderTargets createRenderTargets(MemoryAllocator& allocator, VkExtent2D extent);
void destroyRenderTargets(MemoryAllocator& allocator, RenderTargets& targets);

// Records: both targets, in TRANSFER_SRC_OPTIMAL, -> readback buffers. The frame graph puts
// them in that layout and makes the copies host-visible.
void recordReadback(VkCommandBuffer command_buffer, const RenderTargets& targets);

}  // namespace polis
