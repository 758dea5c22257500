#pragma once
// GPU-driven culling (shaders/cull.comp): a batch is a list of objects with bounds and one
// payload each (a draw command or an instance). Each frame the compute pass tests every object
// against the view frustum, picks a distance level (LOD), and writes the payloads of the
// visible ones, compacted and in their original order, per level, plus the counts the indirect
// draws consume. The depth and the colour pass draw the same output, so their depth agrees.
#include <vulkan/vulkan.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "engine/resources.hpp"
#include "shaders/shared/culling.h"

namespace polis {

struct Camera;
struct Device;
struct GpuContext;
struct MemoryAllocator;

// One compute pipeline; a module holds one for all its batches.
struct CullPipeline {
  std::vector<VkDescriptorSetLayoutBinding> bindings;  // cull.comp's set 0, reflected
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
};
CullPipeline createCullPipeline(VkDevice device);
void destroyCullPipeline(VkDevice device, CullPipeline& pipeline);

struct CullBatchDesc {
  std::span<const gpu::CullObject> objects;  // bounds in local metres, grown by any margin
  uint32_t payload_words = 5;                // <= gpu::kCullMaxPayloadWords
  uint32_t mode = gpu::kCullModeCommands;
  // Distance levels (1 .. kCullMaxLods); an object at distance d from the eye (nearest point
  // of its box) goes to level 1 from lod_distances_m[0] on, level 2 from [1].
  uint32_t levels = 1;
  std::array<float, 2> lod_distances_m{std::numeric_limits<float>::max(),
                                       std::numeric_limits<float>::max()};
  // kCullModeInstances: per level a VkDrawIndexedIndirectCommand (or a VkDrawIndirectCommand
  // in the first four words) whose instance count the pass fills in.
  std::span<const uint32_t> command_templates;
  // Payloads: `source`, a storage buffer the caller keeps alive as long as the batch holds
  // object i at i * payload_words words, or else `payloads`, uploaded into the batch.
  // kCullModeCommands holds one command per level and object: level l of object i at
  // (i * levels + l) * payload_words; the output is one list of the chosen levels' commands
  // in the objects' order, its draw count readCullCounts().x.
  VkBuffer source = VK_NULL_HANDLE;
  std::span<const uint32_t> payloads;
  VkBufferUsageFlags output_usage = VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT;  // or VERTEX_BUFFER_BIT
  // kCullModeInstances, one level, a non-indexed template: objects sorted by the bin in their
  // lo.w (0 .. bins - 1) get a command per bin (binCommandOffset); 1: no bins.
  uint32_t bins = 1;
};

struct CullBatch {
  uint32_t object_count = 0;  // 0: an empty batch, nothing created
  uint32_t payload_words = 0, levels = 1, mode = 0, bins = 1;
  std::array<float, 2> lod_distances_m{};
  Buffer objects, payloads, output, state, groups, readback;
  VkBuffer source = VK_NULL_HANDLE;  // payloads.buffer or the caller's
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VkDescriptorSet set = VK_NULL_HANDLE;

  // Where level `level`'s compacted payloads start in `output`, in bytes (kCullModeInstances;
  // commands are one list at 0).
  VkDeviceSize levelOffset(uint32_t level) const {
    return VkDeviceSize(level) * object_count * payload_words * 4;
  }
  // In `state`: the draw count (kCullModeCommands), a level's command (kCullModeInstances) and
  // the draw count of such a command, always 1 (see recordIndirectDraw).
  static constexpr VkDeviceSize kCountOffset = 0;
  static constexpr VkDeviceSize kSingleDrawCountOffset = 12;
  static VkDeviceSize commandOffset(uint32_t level) { return 16 + VkDeviceSize(level) * 20; }
  // In `state`: bin `bin`'s command (a VkDrawIndirectCommand), drawn with kSingleDrawCountOffset.
  static VkDeviceSize binCommandOffset(uint32_t bin) {
    return offsetof(gpu::CullState, bin_commands) + VkDeviceSize(bin) * 20;
  }
};

// Uploads through gpu.staging without waiting.
CullBatch createCullBatch(GpuContext& gpu, const CullPipeline& pipeline, const CullBatchDesc& desc);
void destroyCullBatch(MemoryAllocator& allocator, VkDevice device, CullBatch& batch);

struct CullView {
  std::array<glm::vec4, 5> planes{};  // engine/frustum.hpp's planes, rounded to float
  glm::vec3 eye{0};
  bool frustum = true;  // false: keep every object (levels still by distance)
  bool lod = true;      // false: every object at level 0
  // Set (both > 0): the switch distances for every batch, in place of each batch's own.
  std::array<float, 2> lod_distances_m{0, 0};
};
CullView cullView(const glm::mat4& view_proj, const glm::dvec3& eye);

// Records all three phases for every batch, with the barriers between them, then makes the
// output visible to indirect draws and vertex input and copies the counts for
// readCullCounts(). Outside any render pass.
//
// Draw the output only through the Count variants (vkCmdDraw*IndirectCount), one-command draws
// with kSingleDrawCountOffset as their count: lavapipe (Mesa 22.3) keeps the count buffer of
// the last vkCmdDrawIndexedIndirectCount in its command-buffer state and clamps every later
// vkCmdDraw*Indirect of the command buffer to the count it reads there, so after the
// buildings' count draws (0 when no building is in view) later walls, trees and detail
// meshes were dropped.
void recordCull(VkCommandBuffer command_buffer, const CullPipeline& pipeline,
                std::span<const CullBatch* const> batches, const CullView& view);

// Objects drawn per level by the last recorded frame, once it finished. kCullModeCommands: x
// every object drawn, y and z those of them drawn at levels 1 and 2.
glm::uvec4 readCullCounts(const CullBatch& batch);
// kCullModeCommands: the indices the last recorded frame's drawn commands draw, once it
// finished (0 for instances).
uint32_t readCullDrawnIndices(const CullBatch& batch);

}  // namespace polis
