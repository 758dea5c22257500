#pragma once
// Pipeline statistics queries counting fragment shader invocations, one query per pass.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

namespace polis {

struct StatisticsQueries {
  VkQueryPool pool = VK_NULL_HANDLE;
  uint32_t count = 0;
};

StatisticsQueries createStatisticsQueries(VkDevice device, uint32_t count);
void destroyStatisticsQueries(VkDevice device, StatisticsQueries& queries);

// Outside rendering, before the frame's first beginStatistics.
void resetStatistics(VkCommandBuffer command_buffer, const StatisticsQueries& queries);
// Begin before vkCmdBeginRendering and end after vkCmdEndRendering so the query spans the pass.
void beginStatistics(VkCommandBuffer command_buffer, const StatisticsQueries& queries,
                     uint32_t index);
void endStatistics(VkCommandBuffer command_buffer, const StatisticsQueries& queries,
                   uint32_t index);

// After the command buffer completed: queries [first, first + count), each begun and ended.
std::vector<uint64_t> readStatistics(VkDevice device, const StatisticsQueries& queries,
                                     uint32_t first, uint32_t count);

}  // namespace polis
