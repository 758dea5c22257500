#include "engine/modules/culled_ranges.hpp"

#include <algorithm>
#include <limits>

namespace polis {

std::vector<MeshRange> coverIndexRanges(std::span<const MeshRange> ranges, uint32_t index_count) {
  std::vector<MeshRange> sorted;
  for (MeshRange r : ranges) {
    if (r.first_index >= index_count) continue;
    r.index_count = std::min(r.index_count, index_count - r.first_index);
    if (r.index_count > 0) sorted.push_back(r);
  }
  std::sort(sorted.begin(), sorted.end(),
            [](const MeshRange& a, const MeshRange& b) { return a.first_index < b.first_index; });
  std::vector<MeshRange> covered;
  uint32_t next = 0;
  for (MeshRange r : sorted) {
    // Overlapping ranges would draw triangles twice: only what is new of each counts.
    if (r.first_index + r.index_count <= next) continue;
    if (r.first_index > next) covered.push_back({next, r.first_index - next});
    const uint32_t first = std::max(r.first_index, next);
    covered.push_back({first, r.first_index + r.index_count - first});
    next = r.first_index + r.index_count;
  }
  if (next < index_count) covered.push_back({next, index_count - next});
  return covered;
}

CullBatch createRangeCullBatch(GpuContext& gpu, const CullPipeline& pipeline,
                               std::span<const MeshVertex> vertices,
                               std::span<const uint32_t> indices, std::span<const MeshRange> ranges,
                               float margin_m, const RangeLevels& levels) {
  const bool leveled = levels.levels > 1 && levels.ranges.size() == ranges.size() * levels.levels;
  std::vector<gpu::CullObject> objects;
  std::vector<uint32_t> commands;
  objects.reserve(ranges.size());
  commands.reserve(ranges.size() * 5 * (leveled ? levels.levels : 1));
  for (std::size_t k = 0; k < ranges.size(); ++k) {
    const MeshRange& r = ranges[k];
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (uint32_t i = r.first_index; i < r.first_index + r.index_count; ++i) {
      if (indices[i] >= vertices.size()) continue;  // the rasteriser would skip it too
      lo = glm::min(lo, vertices[indices[i]].position);
      hi = glm::max(hi, vertices[indices[i]].position);
    }
    // A range with no valid vertex keeps inverted bounds: never drawn, as it draws nothing.
    if (lo.x <= hi.x) lo -= glm::vec3(margin_m), hi += glm::vec3(margin_m);
    objects.push_back({glm::vec4(lo, 0), glm::vec4(hi, 0)});
    if (!leveled) {
      commands.insert(commands.end(), {r.index_count, 1u, r.first_index, 0u, 0u});
      continue;
    }
    for (uint32_t l = 0; l < levels.levels; ++l) {
      const MeshLodLevel& level = levels.ranges[k * levels.levels + l];
      commands.insert(commands.end(), {level.index_count, 1u, level.first_index, 0u, 0u});
    }
  }
  CullBatchDesc desc;
  desc.objects = objects;
  desc.payload_words = 5;
  if (leveled) {
    desc.levels = levels.levels;
    desc.lod_distances_m = levels.lod_distances_m;
  }
  desc.mode = gpu::kCullModeCommands;
  desc.payloads = commands;
  desc.output_usage = VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT;
  return createCullBatch(gpu, pipeline, desc);
}

void drawCulledRanges(VkCommandBuffer command_buffer, const CullBatch& batch) {
  if (batch.object_count == 0) return;
  vkCmdDrawIndexedIndirectCount(command_buffer, batch.output.buffer, 0, batch.state.buffer,
                                CullBatch::kCountOffset, batch.object_count, 5 * sizeof(uint32_t));
}

}  // namespace polis
