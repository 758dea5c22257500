#pragma once
// Plain handle structs for GPU resources and free functions to create and destroy them.
// Memory comes from the block sub-allocator (memory.hpp); host-visible resources stay mapped.
#include <vulkan/vulkan.h>

#include "engine/memory.hpp"

namespace polis {

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  Allocation allocation;
  VkDeviceSize size = 0;
  void* data = nullptr;  // Upload/Readback usages: mapped, coherent; nullptr for DeviceLocal
};

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  Allocation allocation;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{};
};

// size > 0. Created on allocator.device.
Buffer createBuffer(MemoryAllocator& allocator, VkDeviceSize size, VkBufferUsageFlags usage,
                    MemoryUsage memory);
void destroyBuffer(MemoryAllocator& allocator, Buffer& buffer);

// Single-mip, single-layer 2D image in optimal tiling plus a view of `aspect`.
Image createImage2D(MemoryAllocator& allocator, VkExtent2D extent, VkFormat format,
                    VkImageUsageFlags usage, VkImageAspectFlags aspect);
void destroyImage(MemoryAllocator& allocator, Image& image);

// The whole colour or depth aspect of a single-mip, single-layer image.
VkImageSubresourceRange wholeImage(VkImageAspectFlags aspect);

}  // namespace polis
