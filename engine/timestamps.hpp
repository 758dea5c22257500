#pragma once
// GPU timestamps around passes, converted to milliseconds with timestampPeriod.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

#include "engine/renderer.hpp"

namespace polis {

struct Device;

struct TimestampQueries {
  VkQueryPool pool = VK_NULL_HANDLE;
  uint32_t max_passes = 0;
  double period_ns = 1;            // VkPhysicalDeviceLimits::timestampPeriod
  uint64_t valid_mask = 0;         // from the queue's timestampValidBits; 0: timestamps unsupported
  std::vector<std::string> names;  // passes begun since the last reset, slot order
  // CPU devices (llvmpipe) bin a timestamp like a draw: it is written when the rasterizer
  // threads reach it, which is only once the commands after it are binned too, so a pass's
  // vertex work was counted in the pass before it. Settled, each write is flushed at once
  // and stamps the moment everything before it is done.
  bool settle = false;
};

TimestampQueries createTimestampQueries(const Device& device, uint32_t max_passes);
void destroyTimestampQueries(VkDevice device, TimestampQueries& queries);

// Records the query reset; call outside rendering, before the first beginTimestamp of a frame.
void resetTimestamps(VkCommandBuffer command_buffer, TimestampQueries& queries);
// Returns the pass slot for endTimestamp. Both write at ALL_COMMANDS, so a pass is measured
// from the moment all earlier work is done to the moment its own work is done (on a CPU
// device, what the pass adds to the frame: its vertex work may overlap the rasterisation of
// the pass before).
uint32_t beginTimestamp(VkCommandBuffer command_buffer, TimestampQueries& queries,
                        const char* name);
void endTimestamp(VkCommandBuffer command_buffer, TimestampQueries& queries, uint32_t slot);

// After the command buffer completed: one entry per begun pass, in order. Empty when unsupported.
std::vector<PassTiming> readTimestamps(VkDevice device, const TimestampQueries& queries);

}  // namespace polis
