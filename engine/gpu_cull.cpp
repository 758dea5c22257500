#include "engine/gpu_cull.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <limits>
#include <vector>

#include "engine/barriers.hpp"
#include "engine/device.hpp"
#include "engine/shader_reflection.hpp"
#include "engine/fatal.hpp"
#include "engine/frustum.hpp"
#include "engine/pipeline.hpp"
#include "engine/render_module.hpp"
#include "engine/staging.hpp"
#include "engine/vk_check.hpp"

namespace polis {
namespace {

static_assert(sizeof(gpu::CullObject) == 32);
static_assert(sizeof(gpu::CullState) == 112 + 4 * (16 + 80));
static_assert(offsetof(gpu::CullState, drawn_indices) == 96);
static_assert(sizeof(gpu::CullParams) == 128);

Buffer storage(MemoryAllocator& allocator, VkDeviceSize size, VkBufferUsageFlags extra) {
  return createBuffer(allocator, std::max<VkDeviceSize>(size, 16),
                      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT | extra,
                      MemoryUsage::DeviceLocal);
}

void computeToCompute(VkCommandBuffer command_buffer) {
  recordMemoryDependency(command_buffer, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                         VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                         VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

}  // namespace

CullPipeline createCullPipeline(VkDevice device) {
  CullPipeline p;
  constexpr std::string_view kShader[] = {"cull.comp"};
  const ShaderInterface shader = reflectShaders(kShader);
  p.bindings = shader.sets.at(0);
  ENGINE_REQUIRE(shader.push_constants.size == sizeof(gpu::CullParams),
                 "cull.comp: its push constants are not gpu::CullParams");
  p.set_layout = createSetLayout(device, p.bindings);
  VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout.setLayoutCount = 1;
  layout.pSetLayouts = &p.set_layout;
  layout.pushConstantRangeCount = 1;
  layout.pPushConstantRanges = &shader.push_constants;
  VK_CHECK(vkCreatePipelineLayout(device, &layout, nullptr, &p.layout));
  VkComputePipelineCreateInfo compute{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  compute.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  compute.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  compute.stage.module = createShaderModule(device, "cull.comp");
  compute.stage.pName = "main";
  compute.layout = p.layout;
  VK_CHECK(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &compute, nullptr, &p.pipeline));
  vkDestroyShaderModule(device, compute.stage.module, nullptr);
  return p;
}

void destroyCullPipeline(VkDevice device, CullPipeline& p) {
  if (p.pipeline) vkDestroyPipeline(device, p.pipeline, nullptr);
  if (p.layout) vkDestroyPipelineLayout(device, p.layout, nullptr);
  if (p.set_layout) vkDestroyDescriptorSetLayout(device, p.set_layout, nullptr);
  p = {};
}

CullBatch createCullBatch(GpuContext& gpu, const CullPipeline& pipeline, const CullBatchDesc& desc) {
  ENGINE_REQUIRE(desc.payload_words >= 1 && desc.payload_words <= gpu::kCullMaxPayloadWords,
                 "createCullBatch: payload_words must be in [1, kCullMaxPayloadWords]");
  ENGINE_REQUIRE(desc.levels >= 1 && desc.levels <= gpu::kCullMaxLods,
                 "createCullBatch: levels must be in [1, kCullMaxLods]");
  const bool commands = desc.mode == gpu::kCullModeCommands;
  const std::size_t per_object = desc.payload_words * (commands ? desc.levels : 1);
  ENGINE_REQUIRE(desc.source || desc.payloads.size() == desc.objects.size() * per_object,
                 "createCullBatch: payloads must hold payload_words per object (commands: and level)");
  ENGINE_REQUIRE(desc.command_templates.size() <= gpu::kCullMaxLods * 5,
                 "createCullBatch: at most five command words per level");
  ENGINE_REQUIRE(desc.bins >= 1 && desc.bins <= gpu::kCullMaxBins &&
                     (desc.bins == 1 || (desc.levels == 1 && desc.mode == gpu::kCullModeInstances)),
                 "createCullBatch: bins must be in [1, kCullMaxBins], with one level of instances");
  CullBatch b;
  if (desc.objects.empty()) return b;
  b.object_count = static_cast<uint32_t>(desc.objects.size());
  b.payload_words = desc.payload_words;
  b.levels = desc.levels;
  b.mode = desc.mode;
  b.bins = desc.bins;
  b.lod_distances_m = desc.lod_distances_m;
  MemoryAllocator& a = gpu.allocator;
  StagingRing& staging = gpu.staging;
  try {
    b.objects = storage(a, desc.objects.size_bytes(), 0);
    stageBufferUpload(staging, b.objects.buffer, 0, desc.objects.data(), desc.objects.size_bytes());
    b.source = desc.source;
    if (!b.source) {
      b.payloads = storage(a, desc.payloads.size_bytes(), 0);
      stageBufferUpload(staging, b.payloads.buffer, 0, desc.payloads.data(), desc.payloads.size_bytes());
      b.source = b.payloads.buffer;
    }
    b.output = storage(a, b.levelOffset(commands ? 1 : b.levels), desc.output_usage);
    b.state = storage(a, sizeof(gpu::CullState),
                      VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    gpu::CullState initial{};
    std::copy(desc.command_templates.begin(), desc.command_templates.end(), initial.commands);
    stageBufferUpload(staging, b.state.buffer, 0, &initial, sizeof(initial));
    const uint32_t group_count = (b.object_count + gpu::kCullGroupSize - 1) / gpu::kCullGroupSize;
    b.groups = storage(a, VkDeviceSize(group_count) * 16, 0);
    b.readback = createBuffer(a, 32, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback);
  } catch (const GpuMemoryExhausted&) {
    // What was made may be the destination of staged copies: they finish first.
    waitStaging(staging, flushStaging(staging));
    destroyCullBatch(a, gpu.device.device, b);
    throw;
  }
  std::memset(b.readback.data, 0, 32);

  VkDevice device = gpu.device.device;
  DescriptorSets sets = allocateDescriptorSets(device, pipeline.set_layout, pipeline.bindings, 1);
  b.pool = sets.pool;
  b.set = sets.sets[0];
  const std::pair<uint32_t, VkBuffer> buffers[] = {{gpu::kCullObjectsBinding, b.objects.buffer},
                                                   {gpu::kCullSourceBinding, b.source},
                                                   {gpu::kCullOutputBinding, b.output.buffer},
                                                   {gpu::kCullStateBinding, b.state.buffer},
                                                   {gpu::kCullGroupsBinding, b.groups.buffer}};
  for (const auto& [binding, buffer] : buffers)
    writeBufferDescriptor(device, b.set, pipeline.bindings, binding, buffer);
  return b;
}

void destroyCullBatch(MemoryAllocator& allocator, VkDevice device, CullBatch& b) {
  for (Buffer* buffer : {&b.objects, &b.payloads, &b.output, &b.state, &b.groups, &b.readback})
    if (buffer->buffer) destroyBuffer(allocator, *buffer);
  if (b.pool) vkDestroyDescriptorPool(device, b.pool, nullptr);
  b = {};
}

CullView cullView(const glm::mat4& view_proj, const glm::dvec3& eye) {
  const Frustum frustum = frustumFromViewProjection(view_proj);
  CullView view;
  for (std::size_t i = 0; i < view.planes.size(); ++i) view.planes[i] = glm::vec4(frustum.planes[i]);
  view.eye = glm::vec3(eye);
  return view;
}

void recordCull(VkCommandBuffer command_buffer, const CullPipeline& pipeline,
                std::span<const CullBatch* const> batches, const CullView& view) {
  if (std::none_of(batches.begin(), batches.end(),
                   [](const CullBatch* b) { return b->object_count > 0; }))
    return;
  vkCmdBindPipeline(command_buffer, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.pipeline);
  gpu::CullParams params{};
  for (std::size_t i = 0; i < view.planes.size(); ++i) params.planes[i] = view.planes[i];
  params.eye = glm::vec4(view.eye, view.frustum ? 1.0f : 0.0f);
  for (uint32_t phase = gpu::kCullPhaseCount; phase <= gpu::kCullPhaseScatter; ++phase) {
    for (const CullBatch* b : batches) {
      if (b->object_count == 0) continue;
      constexpr float kFar = std::numeric_limits<float>::max();
      const bool given = view.lod_distances_m[0] > 0 && view.lod_distances_m[1] > 0;
      const std::array<float, 2> lod = given ? view.lod_distances_m : b->lod_distances_m;
      params.lod = view.lod ? glm::vec4(lod[0], lod[1], 0, 0) : glm::vec4(kFar, kFar, 0, 0);
      params.params = glm::uvec4(b->object_count, b->payload_words,
                                 b->levels | (b->mode << 8) | (b->bins << 16), phase);
      vkCmdBindDescriptorSets(command_buffer, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout, 0, 1,
                              &b->set, 0, nullptr);
      vkCmdPushConstants(command_buffer, pipeline.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0,
                         sizeof(params), &params);
      const uint32_t groups = (b->object_count + gpu::kCullGroupSize - 1) / gpu::kCullGroupSize;
      vkCmdDispatch(command_buffer, phase == gpu::kCullPhaseScan ? 1 : groups, 1, 1);
    }
    if (phase != gpu::kCullPhaseScatter) computeToCompute(command_buffer);
  }
  // The copy below reads the counts; the draws that read the output are later passes, whose
  // barrier the frame graph derives from "cull.draws" (engine/frame_pipeline.cpp).
  recordMemoryDependency(command_buffer, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                         VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                         VK_ACCESS_2_TRANSFER_READ_BIT);
  for (const CullBatch* b : batches) {
    if (b->object_count == 0) continue;
    const VkBufferCopy counts[2] = {{0, 0, 16}, {offsetof(gpu::CullState, drawn_indices), 16, 4}};
    vkCmdCopyBuffer(command_buffer, b->state.buffer, b->readback.buffer, 2, counts);
  }
  // The host reads the copies once the frame's fence signalled. Vertex input is in the
  // destination too although no draw reads `readback`: synchronization validation (layers
  // 1.3.239) takes a non-indexed draw's instance-rate vertex range as vertexCount * stride from
  // the bound offset, unclamped, so a proxy draw (30 vertices over 80-byte walls) reaches past
  // a small piece's instance buffer into the readback buffers allocated after it and reports
  // SYNC-HAZARD-READ-AFTER-WRITE against these copies. The extra stage costs nothing where
  // the barrier is recorded anyway.
  recordMemoryDependency(command_buffer, VK_PIPELINE_STAGE_2_COPY_BIT,
                         VK_ACCESS_2_TRANSFER_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_HOST_BIT | VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT,
                         VK_ACCESS_2_HOST_READ_BIT | VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT);
}

glm::uvec4 readCullCounts(const CullBatch& batch) {
  if (batch.object_count == 0) return glm::uvec4(0);
  glm::uvec4 counts;
  std::memcpy(&counts, batch.readback.data, 16);
  return counts;
}

uint32_t readCullDrawnIndices(const CullBatch& batch) {
  if (batch.object_count == 0 || batch.mode != gpu::kCullModeCommands) return 0;
  uint32_t indices;
  std::memcpy(&indices, static_cast<const uint8_t*>(batch.readback.data) + 16, 4);
  return indices;
}

}  // namespace polis
