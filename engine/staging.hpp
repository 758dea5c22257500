#pragma once
// Staging ring: a persistently mapped host-visible buffer that uploads stream through.
// Staged bytes are copied into the ring and recorded as copy commands; a batch is submitted
// whenever it reaches chunk_size (or the ring wraps) and signals the next value of a timeline
// semaphore. Reusing ring space waits (vkWaitSemaphores) only for the value of the batch that
// last used that space; there is no queue-wide wait. Consumers on the GPU wait for
// `last_submitted` on `timeline` before reading uploaded data.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <deque>
#include <vector>

#include "engine/resources.hpp"

namespace polis {

struct Device;

inline constexpr VkDeviceSize kStagingRingSize = 32ull << 20;  // bounds host memory in flight
inline constexpr VkDeviceSize kStagingChunkSize = 4ull << 20;  // copies overlap the next memcpy

struct StagingRing {
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  Buffer buffer;  // Upload memory
  VkDeviceSize chunk_size = kStagingChunkSize;
  VkSemaphore timeline = VK_NULL_HANDLE;
  uint64_t last_submitted = 0;  // signal value of the newest submitted batch; 0: none yet
  VkCommandPool pool = VK_NULL_HANDLE;

  struct Submitted {
    VkDeviceSize begin, end;  // ring bytes the batch read from
    uint64_t value;           // timeline value its completion signals
  };
  std::deque<Submitted> in_flight;  // oldest first
  struct Recycled {
    VkCommandBuffer command_buffer;
    uint64_t value;  // reusable once the timeline reaches it
  };
  std::vector<Recycled> command_buffers;

  VkCommandBuffer recording = VK_NULL_HANDLE;  // the open batch
  uint64_t recording_slot = 0;
  VkDeviceSize batch_begin = 0;
  VkDeviceSize head = 0;  // next free byte

  // Counters for tests and benchmarks.
  uint64_t host_waits = 0;
  uint64_t batches_submitted = 0;
};

// ring_size and chunk_size are in bytes; chunk_size <= ring_size / 2 so that one batch can be in
// flight on the GPU while the next is filled.
StagingRing createStagingRing(const Device& device, MemoryAllocator& allocator,
                              VkDeviceSize ring_size = kStagingRingSize,
                              VkDeviceSize chunk_size = kStagingChunkSize);
// Waits for every submitted batch, then frees everything.
void destroyStagingRing(StagingRing& ring, MemoryAllocator& allocator);

// Copies `size` bytes from `data` into `destination` at `destination_offset` (the buffer needs
// VK_BUFFER_USAGE_TRANSFER_DST_BIT). Any size: larger uploads are split into chunks. The copy
// happens on the GPU after a later flushStaging() (or when a chunk fills).
void stageBufferUpload(StagingRing& ring, VkBuffer destination, VkDeviceSize destination_offset,
                       const void* data, VkDeviceSize size);

// Submits the open batch, if any. Returns the value that signals completion of everything staged
// so far (0 when nothing was ever staged).
uint64_t flushStaging(StagingRing& ring);

// The timeline value whose completion covers everything staged so far, without submitting: the
// open batch's value-to-be when one is recording. A resource staged into may be destroyed once
// stagingCompleted() reaches it (deferred destruction, no host wait).
uint64_t stagingPendingValue(const StagingRing& ring);
// The value the GPU has reached (vkGetSemaphoreCounterValue).
uint64_t stagingCompleted(const StagingRing& ring);

// Host wait until the timeline reaches `value`; for shutdown, tests and resource replacement.
void waitStaging(StagingRing& ring, uint64_t value);

}  // namespace polis
