#include "engine/resources.hpp"

#include "engine/vk_check.hpp"

namespace polis {

Buffer createBuffer(MemoryAllocator& allocator, VkDeviceSize size, VkBufferUsageFlags usage,
                    MemoryUsage memory) {
  ENGINE_REQUIRE(size > 0, "createBuffer: size must be > 0");
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;

  Buffer buffer;
  buffer.size = size;
  VK_CHECK(vkCreateBuffer(allocator.device, &info, nullptr, &buffer.buffer));
  VkMemoryRequirements requirements;
  vkGetBufferMemoryRequirements(allocator.device, buffer.buffer, &requirements);
  try {
    buffer.allocation = allocateMemory(allocator, requirements, memory, ResourceKind::Linear);
  } catch (const GpuMemoryExhausted&) {
    vkDestroyBuffer(allocator.device, buffer.buffer, nullptr);
    throw;
  }
  VK_CHECK(vkBindBufferMemory(allocator.device, buffer.buffer, buffer.allocation.memory,
                              buffer.allocation.offset));
  buffer.data = buffer.allocation.mapped;
  return buffer;
}

void destroyBuffer(MemoryAllocator& allocator, Buffer& buffer) {
  if (buffer.buffer) vkDestroyBuffer(allocator.device, buffer.buffer, nullptr);
  freeMemory(allocator, buffer.allocation);
  buffer = {};
}

VkImageSubresourceRange wholeImage(VkImageAspectFlags aspect) { return {aspect, 0, 1, 0, 1}; }

Image createImage2D(MemoryAllocator& allocator, VkExtent2D extent, VkFormat format,
                    VkImageUsageFlags usage, VkImageAspectFlags aspect) {
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {extent.width, extent.height, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;

  Image image;
  image.format = format;
  image.extent = extent;
  VK_CHECK(vkCreateImage(allocator.device, &info, nullptr, &image.image));
  VkMemoryRequirements requirements;
  vkGetImageMemoryRequirements(allocator.device, image.image, &requirements);
  try {
    image.allocation =
        allocateMemory(allocator, requirements, MemoryUsage::DeviceLocal, ResourceKind::Optimal);
  } catch (const GpuMemoryExhausted&) {
    vkDestroyImage(allocator.device, image.image, nullptr);
    throw;
  }
  VK_CHECK(vkBindImageMemory(allocator.device, image.image, image.allocation.memory,
                             image.allocation.offset));

  VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view.image = image.image;
  view.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view.format = format;
  view.subresourceRange = wholeImage(aspect);
  VK_CHECK(vkCreateImageView(allocator.device, &view, nullptr, &image.view));
  return image;
}

void destroyImage(MemoryAllocator& allocator, Image& image) {
  if (image.view) vkDestroyImageView(allocator.device, image.view, nullptr);
  if (image.image) vkDestroyImage(allocator.device, image.image, nullptr);
  freeMemory(allocator, image.allocation);
  image = {};
}

}  // namespace polis
