#include "engine/timestamps.hpp"

#include "engine/barriers.hpp"
#include "engine/device.hpp"
#include "engine/vk_check.hpp"

namespace polis {

TimestampQueries createTimestampQueries(const Device& device, uint32_t max_passes) {
  TimestampQueries queries;
  queries.max_passes = max_passes;
  queries.period_ns = device.properties.limits.timestampPeriod;
  const uint32_t bits = device.timestamp_valid_bits;
  queries.valid_mask = bits >= 64 ? ~0ull : (bits == 0 ? 0 : (1ull << bits) - 1);
  queries.settle = device.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
  if (!queries.valid_mask) return queries;

  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = 2 * max_passes;
  VK_CHECK(vkCreateQueryPool(device.device, &info, nullptr, &queries.pool));
  return queries;
}

void destroyTimestampQueries(VkDevice device, TimestampQueries& queries) {
  if (queries.pool) vkDestroyQueryPool(device, queries.pool, nullptr);
  queries = {};
}

void resetTimestamps(VkCommandBuffer command_buffer, TimestampQueries& queries) {
  queries.names.clear();
  if (queries.pool) vkCmdResetQueryPool(command_buffer, queries.pool, 0, 2 * queries.max_passes);
}

namespace {

void writeTimestamp(VkCommandBuffer command_buffer, const TimestampQueries& queries,
                    uint32_t query) {
  vkCmdWriteTimestamp2(command_buffer, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, queries.pool, query);
  if (!queries.settle) return;
  // lavapipe flushes its binned commands at every barrier: the timestamp's own batch goes to
  // the rasterizer threads now instead of with the next pass's draws.
  recordMemoryDependency(command_buffer, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0,
                         VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0);
}

}  // namespace

uint32_t beginTimestamp(VkCommandBuffer command_buffer, TimestampQueries& queries,
                        const char* name) {
  ENGINE_REQUIRE(queries.names.size() < queries.max_passes,
                 "beginTimestamp: more passes than max_passes");
  const uint32_t slot = static_cast<uint32_t>(queries.names.size());
  queries.names.emplace_back(name);
  if (queries.pool) writeTimestamp(command_buffer, queries, 2 * slot);
  return slot;
}

void endTimestamp(VkCommandBuffer command_buffer, TimestampQueries& queries, uint32_t slot) {
  if (queries.pool) writeTimestamp(command_buffer, queries, 2 * slot + 1);
}

std::vector<PassTiming> readTimestamps(VkDevice device, const TimestampQueries& queries) {
  std::vector<PassTiming> timings;
  if (!queries.pool || queries.names.empty()) return timings;
  const uint32_t count = 2 * static_cast<uint32_t>(queries.names.size());
  std::vector<uint64_t> ticks(count);
  VK_CHECK(vkGetQueryPoolResults(device, queries.pool, 0, count, count * sizeof(uint64_t),
                                 ticks.data(), sizeof(uint64_t),
                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  for (size_t i = 0; i < queries.names.size(); ++i) {
    // Masked subtraction stays right across a counter wrap of fewer than 64 valid bits.
    const uint64_t delta = (ticks[2 * i + 1] - ticks[2 * i]) & queries.valid_mask;
    timings.push_back({queries.names[i], static_cast<double>(delta) * queries.period_ns * 1e-6});
  }
  return timings;
}

}  // namespace polis
