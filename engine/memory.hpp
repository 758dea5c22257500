#pragma once
// Device memory sub-allocated from large blocks: one vkAllocateMemory per 64 MiB block and
// memory type instead of one per resource (drivers cap allocation counts and each costs time).
// Buffers and optimal-tiling images never share a block, which satisfies bufferImageGranularity
// without padding every allocation to it. Allocations larger than a block get a dedicated one.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include "engine/offset_allocator.hpp"

namespace polis {

struct Device;

inline constexpr VkDeviceSize kMemoryBlockSize = 64ull << 20;

enum class MemoryUsage : uint8_t {
  DeviceLocal,  // GPU only: vertex/index buffers, render targets
  Upload,       // host-visible + coherent, persistently mapped: staging, per-frame uniforms
  Readback,     // host-visible + coherent, cached where possible: results copied back to the CPU
};

// Linear: buffers and linear images. Optimal: optimal-tiling images.
enum class ResourceKind : uint8_t { Linear, Optimal };

inline constexpr uint32_t kDedicatedBlock = UINT32_MAX;

// What an allocation holds, for the GPU memory report (polis render --timings). Set per scope
// with MemoryKindScope: the renderer knows what it is uploading, the allocator does not.
enum class MemoryKind : uint8_t {
  Other, Buildings, Terrain, GroundLayers, Instances, Staging, Targets
};
inline constexpr int kMemoryKindCount = 7;
inline constexpr const char* kMemoryKindNames[kMemoryKindCount] = {
    "other", "buildings", "terrain", "ground_layers", "instances", "staging", "targets"};

struct Allocation {
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize offset = 0;
  VkDeviceSize size = 0;
  void* mapped = nullptr;            // host-visible usages: CPU address of `offset`
  uint32_t block = kDedicatedBlock;  // index into MemoryAllocator::blocks
  MemoryKind kind = MemoryKind::Other;
};

struct MemoryBlock {
  VkDeviceMemory memory = VK_NULL_HANDLE;
  uint32_t memory_type = 0;
  ResourceKind kind = ResourceKind::Linear;
  void* mapped = nullptr;  // whole block mapped once when host-visible
  OffsetAllocator ranges;
};

struct MemoryAllocator {
  VkDevice device = VK_NULL_HANDLE;  // resources in resources.hpp are created on this device
  VkPhysicalDeviceMemoryProperties properties{};
  VkDeviceSize block_size = kMemoryBlockSize;
  std::vector<std::unique_ptr<MemoryBlock>> blocks;  // kept until destroy, reused when freed
  uint32_t dedicated_count = 0;                      // live dedicated allocations
  uint32_t live_count = 0;                           // live allocations of either kind
  MemoryKind current_kind = MemoryKind::Other;       // given to new allocations
  VkDeviceSize live_bytes[kMemoryKindCount] = {};    // requested sizes of live allocations
  VkDeviceSize peak_bytes[kMemoryKindCount] = {};
  // Every allocation ever made, never decreased: its growth over a call is what the call
  // allocated, whatever it freed meanwhile.
  VkDeviceSize allocated_bytes[kMemoryKindCount] = {};
  VkDeviceSize peak_total_bytes = 0;  // peak of the sum over kinds
  // Device memory taken from the driver: blocks (kept) and live dedicated allocations.
  VkDeviceSize reserved_bytes = 0;
  // When > 0, taking more from the driver than this fails as if the device had no more
  // (DeviceOptions::memory_limit_bytes): how a small device is tried on any device.
  VkDeviceSize limit_bytes = 0;
};

// Device memory ran out: the driver had none left or MemoryAllocator::limit_bytes was reached.
// what() says what was being allocated and how much was in use. Callers that can make do with
// less (the tile loader) catch it; the resources of the failed call are already released.
class GpuMemoryExhausted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Allocations made while it lives are counted as `kind`; restores the previous kind.
class MemoryKindScope {
 public:
  MemoryKindScope(MemoryAllocator& allocator, MemoryKind kind)
      : m_allocator(allocator), m_previous(allocator.current_kind) {
    allocator.current_kind = kind;
  }
  ~MemoryKindScope() { m_allocator.current_kind = m_previous; }
  MemoryKindScope(const MemoryKindScope&) = delete;
  MemoryKindScope& operator=(const MemoryKindScope&) = delete;

 private:
  MemoryAllocator& m_allocator;
  MemoryKind m_previous;
};

struct MemoryStats {
  uint32_t block_count = 0;
  uint32_t dedicated_count = 0;
  uint32_t live_count = 0;
  VkDeviceSize block_bytes = 0;  // reserved in blocks
  VkDeviceSize used_bytes = 0;   // handed out from blocks
};

// block_size shrinks to an eighth of the smallest heap when that heap is small; limit_bytes
// (MemoryAllocator::limit_bytes) counts as a heap of that size.
MemoryAllocator createMemoryAllocator(const Device& device,
                                      VkDeviceSize block_size = kMemoryBlockSize,
                                      VkDeviceSize limit_bytes = 0);
// All allocations must have been freed (aborts otherwise: a leak is a bug).
void destroyMemoryAllocator(MemoryAllocator& allocator);

// Aborts when no memory type fits or the device is out of memory.
Allocation allocateMemory(MemoryAllocator& allocator, const VkMemoryRequirements& requirements,
                          MemoryUsage usage, ResourceKind kind);
void freeMemory(MemoryAllocator& allocator, Allocation& allocation);

MemoryStats memoryStats(const MemoryAllocator& allocator);

}  // namespace polis
