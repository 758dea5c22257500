#include "engine/staging.hpp"

#include <algorithm>
#include <cstring>

#include "engine/device.hpp"
#include "engine/vk_check.hpp"

namespace polis {
namespace {

// Ring offsets stay 16-byte aligned: enough for buffer-to-buffer copies and for every texel size
// a later image upload could need.
constexpr VkDeviceSize kRingAlignment = 16;

uint64_t completedValue(const StagingRing& ring) {
  uint64_t value = 0;
  VK_CHECK(vkGetSemaphoreCounterValue(ring.device, ring.timeline, &value));
  return value;
}

VkCommandBuffer acquireCommandBuffer(StagingRing& ring) {
  const uint64_t completed = completedValue(ring);
  for (size_t i = 0; i < ring.command_buffers.size(); ++i) {
    if (ring.command_buffers[i].value > completed) continue;
    ring.recording_slot = i;
    VK_CHECK(vkResetCommandBuffer(ring.command_buffers[i].command_buffer, 0));
    return ring.command_buffers[i].command_buffer;
  }
  VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  info.commandPool = ring.pool;
  info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  info.commandBufferCount = 1;
  VkCommandBuffer command_buffer = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateCommandBuffers(ring.device, &info, &command_buffer));
  ring.recording_slot = ring.command_buffers.size();
  ring.command_buffers.push_back({command_buffer, 0});
  return command_buffer;
}

void submitBatch(StagingRing& ring) {
  if (!ring.recording) return;
  VK_CHECK(vkEndCommandBuffer(ring.recording));
  const uint64_t value = ring.last_submitted + 1;

  VkCommandBufferSubmitInfo command_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  command_info.commandBuffer = ring.recording;
  VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signal.semaphore = ring.timeline;
  signal.value = value;
  signal.stageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &command_info;
  submit.signalSemaphoreInfoCount = 1;
  submit.pSignalSemaphoreInfos = &signal;
  VK_CHECK(vkQueueSubmit2(ring.queue, 1, &submit, VK_NULL_HANDLE));

  ring.command_buffers[ring.recording_slot].value = value;
  ring.in_flight.push_back({ring.batch_begin, ring.head, value});
  ring.last_submitted = value;
  ring.recording = VK_NULL_HANDLE;
  ++ring.batches_submitted;
}

// Ring offset of `size` free bytes (size <= chunk_size). May submit the open batch (when it is
// full or the ring wraps) and wait for the batches whose bytes are about to be overwritten.
VkDeviceSize reserve(StagingRing& ring, VkDeviceSize size) {
  VkDeviceSize offset = alignUp(ring.head, kRingAlignment);
  const bool wraps = offset + size > ring.buffer.size;
  if (wraps || (ring.recording && offset + size - ring.batch_begin > ring.chunk_size)) {
    submitBatch(ring);
    if (wraps) offset = 0;
  }
  // Wait for the newest batch that read from [offset, offset + size); values are monotonic, so
  // every older batch is done then too.
  uint64_t needed = 0;
  for (const StagingRing::Submitted& batch : ring.in_flight)
    if (batch.begin < offset + size && offset < batch.end) needed = std::max(needed, batch.value);
  if (needed > 0 && completedValue(ring) < needed) {
    waitStaging(ring, needed);
    ++ring.host_waits;
  }
  const uint64_t completed = completedValue(ring);
  while (!ring.in_flight.empty() && ring.in_flight.front().value <= completed)
    ring.in_flight.pop_front();

  if (!ring.recording) {
    ring.recording = acquireCommandBuffer(ring);
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(ring.recording, &begin));
    ring.batch_begin = offset;
  }
  ring.head = offset + size;
  return offset;
}

}  // namespace

StagingRing createStagingRing(const Device& device, MemoryAllocator& allocator,
                              VkDeviceSize ring_size, VkDeviceSize chunk_size) {
  ENGINE_REQUIRE(chunk_size > 0 && chunk_size <= ring_size / 2,
                 "createStagingRing: chunk_size must be in (0, ring_size / 2]");
  StagingRing ring;
  ring.device = device.device;
  ring.queue = device.queue;
  ring.chunk_size = chunk_size;
  ring.buffer =
      createBuffer(allocator, ring_size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::Upload);

  VkSemaphoreTypeCreateInfo type{VK_STRUCTURE_TYPE_SEMAPHORE_TYPE_CREATE_INFO};
  type.semaphoreType = VK_SEMAPHORE_TYPE_TIMELINE;
  type.initialValue = 0;
  VkSemaphoreCreateInfo semaphore{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  semaphore.pNext = &type;
  VK_CHECK(vkCreateSemaphore(ring.device, &semaphore, nullptr, &ring.timeline));

  VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool.queueFamilyIndex = device.queue_family;
  VK_CHECK(vkCreateCommandPool(ring.device, &pool, nullptr, &ring.pool));
  return ring;
}

void destroyStagingRing(StagingRing& ring, MemoryAllocator& allocator) {
  if (!ring.device) return;
  waitStaging(ring, flushStaging(ring));
  vkDestroyCommandPool(ring.device, ring.pool, nullptr);
  vkDestroySemaphore(ring.device, ring.timeline, nullptr);
  destroyBuffer(allocator, ring.buffer);
  ring = {};
}

void stageBufferUpload(StagingRing& ring, VkBuffer destination, VkDeviceSize destination_offset,
                       const void* data, VkDeviceSize size) {
  const char* bytes = static_cast<const char*>(data);
  while (size > 0) {
    const VkDeviceSize chunk = std::min(size, ring.chunk_size);
    const VkDeviceSize offset = reserve(ring, chunk);
    std::memcpy(static_cast<char*>(ring.buffer.data) + offset, bytes, chunk);
    VkBufferCopy region{offset, destination_offset, chunk};
    vkCmdCopyBuffer(ring.recording, ring.buffer.buffer, destination, 1, &region);
    bytes += chunk;
    destination_offset += chunk;
    size -= chunk;
  }
}

uint64_t flushStaging(StagingRing& ring) {
  submitBatch(ring);
  return ring.last_submitted;
}

uint64_t stagingPendingValue(const StagingRing& ring) {
  return ring.last_submitted + (ring.recording ? 1 : 0);
}

uint64_t stagingCompleted(const StagingRing& ring) { return completedValue(ring); }

void waitStaging(StagingRing& ring, uint64_t value) {
  if (value == 0) return;
  VkSemaphoreWaitInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_WAIT_INFO};
  info.semaphoreCount = 1;
  info.pSemaphores = &ring.timeline;
  info.pValues = &value;
  VK_CHECK(vkWaitSemaphores(ring.device, &info, UINT64_MAX));
}

}  // namespace polis
