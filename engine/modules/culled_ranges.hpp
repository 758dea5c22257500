#pragma once
// Index ranges of one mesh drawn through GPU culling (engine/gpu_cull.hpp): each range (a
// building, a terrain chunk) is one object whose payload is its VkDrawIndexedIndirectCommand;
// the visible ones are drawn with one vkCmdDrawIndexedIndirectCount, in their original order.
#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "engine/input/mesh.hpp"
#include "engine/gpu_cull.hpp"
#include "engine/mesh_lod.hpp"

namespace polis {

// `ranges` clipped to [0, index_count) and sorted, with every index no range covers put into
// ranges of its own, so drawing them all draws every index exactly as one draw would. An empty
// `ranges` gives one range over everything.
std::vector<MeshRange> coverIndexRanges(std::span<const MeshRange> ranges, uint32_t index_count);

// Distance levels of the ranges (engine/range_lod.hpp): range r's level l at r * levels + l,
// drawn from lod_distances_m[l - 1] on (eye to the range's bounds).
struct RangeLevels {
  std::span<const MeshLodLevel> ranges;  // empty: one level, the ranges themselves
  uint32_t levels = 1;
  std::array<float, 2> lod_distances_m{std::numeric_limits<float>::max(),
                                       std::numeric_limits<float>::max()};
};

// One object per range, bounded by the vertices its indices use (level 0's), grown by
// margin_m.
CullBatch createRangeCullBatch(GpuContext& gpu, const CullPipeline& pipeline,
                               std::span<const MeshVertex> vertices,
                               std::span<const uint32_t> indices, std::span<const MeshRange> ranges,
                               float margin_m, const RangeLevels& levels = {});

// The culled draws of `batch` over the bound mesh (bindMesh) and pipeline.
void drawCulledRanges(VkCommandBuffer command_buffer, const CullBatch& batch);

}  // namespace polis
