#include "engine/frame_graph.hpp"

#include <algorithm>

#include "engine/barriers.hpp"
#include "engine/fatal.hpp"
#include "engine/timestamps.hpp"

namespace polis {
namespace {

constexpr VkPipelineStageFlags2 kDepthTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkAccessFlags2 kStorage =
    VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
constexpr VkAccessFlags2 kWriteAccess =
    VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;

bool contains(uint64_t set, uint64_t subset) { return (set & subset) == subset; }

// One use per resource and pass: a pass that reads and writes a resource in several ways
// (colour blended, storage read then written) waits for and publishes the union.
struct MergedUse {
  ResourceId resource;
  AccessInfo info;
  bool discard;
  bool layout_conflict = false;  // an error for images only: buffers have no layout
};

std::vector<MergedUse> merge(const std::vector<ResourceUse>& uses) {
  std::vector<MergedUse> merged;
  for (const ResourceUse& use : uses) {
    const AccessInfo info = accessInfo(use.access);
    auto it = std::find_if(merged.begin(), merged.end(),
                           [&](const MergedUse& m) { return m.resource == use.resource; });
    if (it == merged.end()) {
      merged.push_back({use.resource, info, use.discard});
      continue;
    }
    if (it->info.layout != info.layout && info.layout != VK_IMAGE_LAYOUT_UNDEFINED &&
        it->info.layout != VK_IMAGE_LAYOUT_UNDEFINED)
      it->layout_conflict = true;
    it->info.stages |= info.stages;
    it->info.access |= info.access;
    it->info.writes = it->info.writes || info.writes;
    if (it->info.layout == VK_IMAGE_LAYOUT_UNDEFINED) it->info.layout = info.layout;
    it->discard = it->discard && use.discard;
  }
  return merged;
}

}  // namespace

AccessInfo accessInfo(Access access) {
  switch (access) {
    case Access::TransferWrite:
      return {VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
              VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, true};
    case Access::TransferRead:
      return {VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
              VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, false};
    case Access::ComputeRead:
      return {VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
              VK_IMAGE_LAYOUT_GENERAL, false};
    case Access::ComputeWrite:
      return {VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, kStorage, VK_IMAGE_LAYOUT_GENERAL, true};
    case Access::FragmentRead:
      return {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
              VK_IMAGE_LAYOUT_GENERAL, false};
    case Access::FragmentWrite:
      return {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, kStorage, VK_IMAGE_LAYOUT_GENERAL, true};
    case Access::IndirectRead:
      return {VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT |
                  VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT,
              VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT |
                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
              VK_IMAGE_LAYOUT_UNDEFINED, false};
    case Access::VertexRead:
      return {VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT,
              VK_IMAGE_LAYOUT_UNDEFINED, false};
    case Access::Sampled:
      return {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
              VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, false};
    case Access::DepthWrite:
      return {kDepthTests,
              VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                  VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
              VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, true};
    case Access::DepthRead:
      return {kDepthTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT,
              VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, false};
    case Access::ColorWrite:
      return {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
              VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
              VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, true};
    case Access::HostRead:
      return {VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
              false};
  }
  return {};
}

ResourceId FrameGraph::resource(std::string_view name) {
  for (ResourceId id = 0; id < resources_.size(); ++id)
    if (resources_[id].name == name) return id;
  resources_.push_back({std::string(name)});
  return ResourceId(resources_.size() - 1);
}

void FrameGraph::bindImage(ResourceId id, VkImage image, const VkImageSubresourceRange& range,
                           bool recreated) {
  State& state = resources_.at(id);
  if (state.image == image && !recreated) return;
  const std::string name = state.name;
  state = State{name, image, range};
}

void FrameGraph::resetState(ResourceId id) {
  State& state = resources_.at(id);
  state = State{state.name, state.image, state.range};
}

void FrameGraph::addPass(std::string name, std::vector<ResourceUse> uses,
                         std::function<void(VkCommandBuffer)> record, std::string timer) {
  passes_.push_back({std::move(name), std::move(uses), std::move(record), std::move(timer)});
}

PassBarriers FrameGraph::schedule(const std::vector<ResourceUse>& uses) {
  PassBarriers barriers;
  auto addMemory = [&](VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                       VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access) {
    // Buffers share global barriers: one per distinct source, destinations merged.
    for (VkMemoryBarrier2& b : barriers.memory)
      if (b.srcStageMask == src_stage && b.srcAccessMask == src_access) {
        b.dstStageMask |= dst_stage;
        b.dstAccessMask |= dst_access;
        return;
      }
    VkMemoryBarrier2 b{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    b.srcStageMask = src_stage;
    b.srcAccessMask = src_access;
    b.dstStageMask = dst_stage;
    b.dstAccessMask = dst_access;
    barriers.memory.push_back(b);
  };

  for (const MergedUse& use : merge(uses)) {
    State& state = resources_.at(use.resource);
    const AccessInfo& info = use.info;
    const bool image = state.image != VK_NULL_HANDLE;
    ENGINE_REQUIRE(!image || (info.layout != VK_IMAGE_LAYOUT_UNDEFINED && !use.layout_conflict),
                   "FrameGraph: an image used without a layout, or in two layouts by one pass");
    const VkPipelineStageFlags2 previous = state.write_stages | state.read_stages;
    // A discard transitions from UNDEFINED even in the same layout (the driver may drop the
    // contents), unless nothing ever touched the image.
    const bool transition = image && (state.layout != info.layout || (use.discard && previous != 0));
    // One barrier of this use on the resource: an image barrier (a layout change or not), or
    // a share of the pass's global memory barriers.
    auto addBarrier = [&](VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                          VkImageLayout old_layout) {
      if (image)
        barriers.images.push_back(imageBarrier(state.image, state.range, old_layout, info.layout,
                                               src_stage, src_access, info.stages, info.access));
      else
        addMemory(src_stage, src_access, info.stages, info.access);
    };
    if (transition) {
      addBarrier(previous, state.write_access, use.discard ? VK_IMAGE_LAYOUT_UNDEFINED : state.layout);
      state.layout = info.layout;
      state.write_stages = 0;
      state.write_access = 0;
      state.read_stages = 0;
      state.visible_stages = info.stages;
      state.visible_access = info.access;
    } else if (info.writes) {
      // Write after write: the earlier write made available. Write after read: wait for the
      // readers only; a write some reader waited for is already available, and ordered
      // before those readers, so they are the whole source.
      const bool available = state.visible_stages != 0;
      const VkPipelineStageFlags2 source =
          state.read_stages | (available ? 0 : state.write_stages);
      if (source != 0) addBarrier(source, available ? 0 : state.write_access, state.layout);
    } else if (state.write_stages != 0 &&
               !(contains(state.visible_stages, info.stages) &&
                 contains(state.visible_access, info.access))) {
      // Read after write, not yet visible to this reader.
      addBarrier(state.write_stages, state.write_access, state.layout);
      state.visible_stages |= info.stages;
      state.visible_access |= info.access;
    }

    if (info.writes) {
      state.write_stages = info.stages;
      state.write_access = info.access & kWriteAccess;
      state.visible_stages = 0;
      state.visible_access = 0;
      state.read_stages = 0;
    } else {
      state.read_stages |= info.stages;
    }
  }
  return barriers;
}

void recordBarriers(VkCommandBuffer command_buffer, const PassBarriers& barriers) {
  if (barriers.empty()) return;
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.memoryBarrierCount = uint32_t(barriers.memory.size());
  dependency.pMemoryBarriers = barriers.memory.data();
  dependency.imageMemoryBarrierCount = uint32_t(barriers.images.size());
  dependency.pImageMemoryBarriers = barriers.images.data();
  vkCmdPipelineBarrier2(command_buffer, &dependency);
}

void FrameGraph::execute(VkCommandBuffer command_buffer, TimestampQueries* timestamps) {
  std::string open_timer;
  uint32_t slot = 0;
  for (Pass& pass : passes_) {
    PassBarriers barriers = schedule(pass.uses);
    const bool continues = !pass.timer.empty() && pass.timer == open_timer;
    if (!continues && !open_timer.empty()) {
      endTimestamp(command_buffer, *timestamps, slot);
      open_timer.clear();
    }
    recordBarriers(command_buffer, barriers);
    if (timestamps && !pass.timer.empty() && !continues) {
      slot = beginTimestamp(command_buffer, *timestamps, pass.timer.c_str());
      open_timer = pass.timer;
    }
    if (pass.record) pass.record(command_buffer);
    last_.emplace_back(std::move(pass.name), std::move(barriers));
  }
  if (!open_timer.empty()) endTimestamp(command_buffer, *timestamps, slot);
  passes_.clear();
}

}  // namespace polis
