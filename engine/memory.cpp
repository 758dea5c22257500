#include "engine/memory.hpp"

#include <algorithm>
#include <bit>
#include <cstdio>
#include <string>

#include "engine/device.hpp"
#include "engine/vk_check.hpp"

namespace polis {
namespace {

struct TypeWish {
  VkMemoryPropertyFlags required;
  VkMemoryPropertyFlags preferred;
  VkMemoryPropertyFlags avoided;
};

TypeWish wishFor(MemoryUsage usage) {
  constexpr VkMemoryPropertyFlags kHost =
      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  switch (usage) {
    case MemoryUsage::DeviceLocal:
      return {VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT};
    case MemoryUsage::Upload:
      // Keep uploads out of the small device-local host-visible heap (BAR) on discrete GPUs.
      return {kHost, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT};
    case MemoryUsage::Readback:
      return {kHost, VK_MEMORY_PROPERTY_HOST_CACHED_BIT, 0};
  }
  return {};
}

// UINT32_MAX when no type in type_bits has the required flags.
uint32_t chooseMemoryType(const VkPhysicalDeviceMemoryProperties& properties, uint32_t type_bits,
                          const TypeWish& wish) {
  uint32_t best = UINT32_MAX;
  int best_score = -1;
  for (uint32_t i = 0; i < properties.memoryTypeCount; ++i) {
    const VkMemoryPropertyFlags flags = properties.memoryTypes[i].propertyFlags;
    if (!(type_bits & (1u << i)) || (flags & wish.required) != wish.required) continue;
    int score = 16 + std::popcount(flags & wish.preferred) - std::popcount(flags & wish.avoided);
    if (score > best_score) {
      best = i;
      best_score = score;
    }
  }
  return best;
}

bool hostVisible(const MemoryAllocator& allocator, uint32_t type) {
  return allocator.properties.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
}

std::string mib(VkDeviceSize bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f MiB", double(bytes) / double(1 << 20));
  return text;
}

[[noreturn]] void exhausted(const MemoryAllocator& allocator, VkDeviceSize size, const char* why) {
  throw GpuMemoryExhausted(std::string("out of GPU memory (") + why + ") allocating " + mib(size) +
                           " for " + kMemoryKindNames[static_cast<int>(allocator.current_kind)] + ", " +
                           mib(allocator.reserved_bytes) + " in use" +
                           (allocator.limit_bytes ? " of " + mib(allocator.limit_bytes) : std::string()));
}

VkDeviceMemory allocateDeviceMemory(MemoryAllocator& allocator, VkDeviceSize size, uint32_t type,
                                    void** mapped) {
  if (allocator.limit_bytes && allocator.reserved_bytes + size > allocator.limit_bytes)
    exhausted(allocator, size, "the device memory limit");
  VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  info.allocationSize = size;
  info.memoryTypeIndex = type;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  const VkResult result = vkAllocateMemory(allocator.device, &info, nullptr, &memory);
  if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
    exhausted(allocator, size, "the driver has none left");
  VK_CHECK(result);
  allocator.reserved_bytes += size;
  *mapped = nullptr;
  if (hostVisible(allocator, type))
    VK_CHECK(vkMapMemory(allocator.device, memory, 0, VK_WHOLE_SIZE, 0, mapped));
  return memory;
}

void countAllocation(MemoryAllocator& allocator, Allocation& allocation) {
  allocation.kind = allocator.current_kind;
  const auto k = static_cast<int>(allocation.kind);
  allocator.live_bytes[k] += allocation.size;
  allocator.allocated_bytes[k] += allocation.size;
  allocator.peak_bytes[k] = std::max(allocator.peak_bytes[k], allocator.live_bytes[k]);
  VkDeviceSize total = 0;
  for (VkDeviceSize bytes : allocator.live_bytes) total += bytes;
  allocator.peak_total_bytes = std::max(allocator.peak_total_bytes, total);
}

}  // namespace

MemoryAllocator createMemoryAllocator(const Device& device, VkDeviceSize block_size,
                                      VkDeviceSize limit_bytes) {
  MemoryAllocator allocator;
  allocator.device = device.device;
  allocator.properties = device.memory_properties;
  allocator.limit_bytes = limit_bytes;
  // A limit is the heap a small device would have: its blocks are as small as that device's.
  VkDeviceSize smallest_heap = limit_bytes ? limit_bytes : UINT64_MAX;
  for (uint32_t i = 0; i < allocator.properties.memoryHeapCount; ++i)
    smallest_heap = std::min(smallest_heap, allocator.properties.memoryHeaps[i].size);
  allocator.block_size = std::min(block_size, std::max<VkDeviceSize>(smallest_heap / 8, 1 << 20));
  return allocator;
}

void destroyMemoryAllocator(MemoryAllocator& allocator) {
  ENGINE_REQUIRE(allocator.live_count == 0,
                 "destroyMemoryAllocator: allocations still live (leak)");
  for (auto& block : allocator.blocks) vkFreeMemory(allocator.device, block->memory, nullptr);
  allocator = {};
}

Allocation allocateMemory(MemoryAllocator& allocator, const VkMemoryRequirements& requirements,
                          MemoryUsage usage, ResourceKind kind) {
  const uint32_t type =
      chooseMemoryType(allocator.properties, requirements.memoryTypeBits, wishFor(usage));
  ENGINE_REQUIRE(type != UINT32_MAX, "allocateMemory: no memory type fits the resource and usage");

  Allocation allocation;
  allocation.size = requirements.size;
  if (requirements.size > allocator.block_size) {
    allocation.memory =
        allocateDeviceMemory(allocator, requirements.size, type, &allocation.mapped);
    ++allocator.dedicated_count;
    ++allocator.live_count;
    countAllocation(allocator, allocation);
    return allocation;
  }

  auto place = [&](uint32_t index) {
    MemoryBlock& block = *allocator.blocks[index];
    if (block.memory_type != type || block.kind != kind) return false;
    std::optional<uint64_t> offset =
        block.ranges.allocate(requirements.size, requirements.alignment);
    if (!offset) return false;
    allocation.memory = block.memory;
    allocation.offset = *offset;
    allocation.block = index;
    allocation.mapped = block.mapped ? static_cast<char*>(block.mapped) + *offset : nullptr;
    return true;
  };
  for (uint32_t i = 0; i < allocator.blocks.size(); ++i)
    if (place(i)) {
      ++allocator.live_count;
      countAllocation(allocator, allocation);
      return allocation;
    }

  auto block = std::make_unique<MemoryBlock>(
      MemoryBlock{VK_NULL_HANDLE, type, kind, nullptr, OffsetAllocator(allocator.block_size)});
  block->memory = allocateDeviceMemory(allocator, allocator.block_size, type, &block->mapped);
  allocator.blocks.push_back(std::move(block));
  const bool placed = place(static_cast<uint32_t>(allocator.blocks.size() - 1));
  ENGINE_REQUIRE(placed, "allocateMemory: a fresh block could not hold the allocation");
  ++allocator.live_count;
  countAllocation(allocator, allocation);
  return allocation;
}

void freeMemory(MemoryAllocator& allocator, Allocation& allocation) {
  if (!allocation.memory) return;
  if (allocation.block == kDedicatedBlock) {
    vkFreeMemory(allocator.device, allocation.memory, nullptr);
    allocator.reserved_bytes -= allocation.size;
    --allocator.dedicated_count;
  } else {
    allocator.blocks[allocation.block]->ranges.free(allocation.offset, allocation.size);
  }
  --allocator.live_count;
  allocator.live_bytes[static_cast<int>(allocation.kind)] -= allocation.size;
  allocation = {};
}

MemoryStats memoryStats(const MemoryAllocator& allocator) {
  MemoryStats stats;
  stats.block_count = static_cast<uint32_t>(allocator.blocks.size());
  stats.dedicated_count = allocator.dedicated_count;
  stats.live_count = allocator.live_count;
  for (const auto& block : allocator.blocks) {
    stats.block_bytes += block->ranges.capacity();
    stats.used_bytes += block->ranges.capacity() - block->ranges.freeBytes();
  }
  return stats;
}

}  // namespace polis
