#include "engine/statistics_queries.hpp"

#include "engine/vk_check.hpp"

namespace polis {

StatisticsQueries createStatisticsQueries(VkDevice device, uint32_t count) {
  StatisticsQueries queries;
  queries.count = count;
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS;
  info.queryCount = count;
  info.pipelineStatistics = VK_QUERY_PIPELINE_STATISTIC_FRAGMENT_SHADER_INVOCATIONS_BIT;
  VK_CHECK(vkCreateQueryPool(device, &info, nullptr, &queries.pool));
  return queries;
}

void destroyStatisticsQueries(VkDevice device, StatisticsQueries& queries) {
  if (queries.pool) vkDestroyQueryPool(device, queries.pool, nullptr);
  queries = {};
}

void resetStatistics(VkCommandBuffer command_buffer, const StatisticsQueries& queries) {
  vkCmdResetQueryPool(command_buffer, queries.pool, 0, queries.count);
}

void beginStatistics(VkCommandBuffer command_buffer, const StatisticsQueries& queries,
                     uint32_t index) {
  ENGINE_REQUIRE(index < queries.count, "beginStatistics: index out of range");
  vkCmdBeginQuery(command_buffer, queries.pool, index, 0);
}

void endStatistics(VkCommandBuffer command_buffer, const StatisticsQueries& queries,
                   uint32_t index) {
  vkCmdEndQuery(command_buffer, queries.pool, index);
}

std::vector<uint64_t> readStatistics(VkDevice device, const StatisticsQueries& queries,
                                     uint32_t first, uint32_t count) {
  ENGINE_REQUIRE(first + count <= queries.count, "readStatistics: range out of bounds");
  std::vector<uint64_t> values(count);
  if (count == 0) return values;
  VK_CHECK(vkGetQueryPoolResults(device, queries.pool, first, count, count * sizeof(uint64_t),
                                 values.data(), sizeof(uint64_t),
                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  return values;
}

}  // namespace polis
