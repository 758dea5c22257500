#include "engine/modules/facade_detail.hpp"

#include <cstring>
#include <vector>

#include "engine/barriers.hpp"
#include "engine/shader_reflection.hpp"
#include "engine/device.hpp"
#include "engine/pipeline.hpp"
#include "engine/staging.hpp"
#include "engine/vk_check.hpp"
#include "shaders/shared/facade_detail.h"

namespace polis {
namespace {

static_assert(sizeof(gpu::DetailInstance) == 48);
static_assert(sizeof(DetailVertex) == 28);

constexpr uint32_t kCommandWords = 5;  // VkDrawIndexedIndirectCommand
// The draw count the compaction writes after the commands.
constexpr VkDeviceSize kDrawCountOffset = gpu::kDetailMaxAssets * kCommandWords * 4;
constexpr uint32_t kCounterWords = gpu::kDetailMaxAssets * 3 + 1;
constexpr uint32_t kGroupSize = 64;

Buffer storage(MemoryAllocator& allocator, VkDeviceSize size, VkBufferUsageFlags extra) {
  return createBuffer(allocator, size,
                      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT | extra,
                      MemoryUsage::DeviceLocal);
}

void writeSet(VkDevice device, VkDescriptorSet set, std::span<const Buffer* const> buffers) {
  std::vector<VkDescriptorBufferInfo> infos;
  std::vector<VkWriteDescriptorSet> writes;
  infos.reserve(buffers.size());
  for (uint32_t i = 0; i < buffers.size(); ++i) {
    infos.push_back({buffers[i]->buffer, 0, VK_WHOLE_SIZE});
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = set;
    w.dstBinding = i;
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    w.pBufferInfo = &infos.back();
    writes.push_back(w);
  }
  vkUpdateDescriptorSets(device, uint32_t(writes.size()), writes.data(), 0, nullptr);
}

void computeBarrier(VkCommandBuffer command_buffer) {
  recordMemoryDependency(command_buffer, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                         VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                         VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

// Set 1 of the facade colour pipelines: the request buffers, the baked far LOD, the icons.
// Their shaders are composed at run time (scene/facade_shader), so there is no embedded
// SPIR-V to reflect at start-up; FacadeModule checks each shader it is given against these
// (checkDetailSet).
std::vector<VkDescriptorSetLayoutBinding> detailColorBindings() {
  return {{gpu::kDetailHashBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1,
           VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
          {gpu::kDetailRequestsBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1,
           VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
          {gpu::kDetailBakeBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
           VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
          {gpu::kDetailIconsBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
           VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
}

void writeSamplers(VkDevice device, VkDescriptorSet set, const FacadeTextures& textures) {
  const VkDescriptorImageInfo images[] = {
      {textures.sampler(), textures.bakeView(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
      {textures.sampler(), textures.iconView(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}};
  VkWriteDescriptorSet writes[2]{};
  for (uint32_t i = 0; i < 2; ++i) {
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = set;
    writes[i].dstBinding = i == 0 ? gpu::kDetailBakeBinding : gpu::kDetailIconsBinding;
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    writes[i].pImageInfo = &images[i];
  }
  vkUpdateDescriptorSets(device, 2, writes, 0, nullptr);
}

}  // namespace

FacadeDetail::FacadeDetail(GpuContext& gpu)
    : gpu_(gpu), textures_(std::make_unique<FacadeTextures>(gpu)) {
  VkDevice device = gpu.device.device;
  MemoryAllocator& a = gpu.allocator;
  hash_ = storage(a, gpu::kDetailHashSlots * 4, 0);
  requests_ = storage(a, sizeof(gpu::DetailRequestHeader) +
                             VkDeviceSize(gpu::kDetailMaxInstances) * sizeof(gpu::DetailInstance),
                      VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  asset_draws_ = storage(a, gpu::kDetailMaxAssets * sizeof(gpu::DetailAssetDraw), 0);
  commands_ = storage(a, kDrawCountOffset + 16, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
  counters_ = storage(a, kCounterWords * 4, 0);
  instances_ = storage(a, VkDeviceSize(gpu::kDetailMaxInstances) * sizeof(gpu::DetailInstance),
                       VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  readback_ = createBuffer(a, sizeof(gpu::DetailRequestHeader), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           MemoryUsage::Readback);
  std::memset(readback_.data, 0, sizeof(gpu::DetailRequestHeader));

  color_bindings_ = detailColorBindings();
  color_set_layout_ = createSetLayout(device, color_bindings_);
  DescriptorSets color_sets = allocateDescriptorSets(device, color_set_layout_, color_bindings_, 1);
  pool_ = color_sets.pool;
  color_set_ = color_sets.sets[0];
  constexpr std::string_view kCompact[] = {"facade_detail_compact.comp"};
  compact_interface_ = reflectShaders(kCompact);
  ENGINE_REQUIRE(compact_interface_.push_constants.size == 8,
                 "facade_detail_compact.comp: push constants are not {phase, asset count}");
  compact_set_layout_ = createSetLayout(device, compact_interface_.set(0));
  DescriptorSets compact_sets =
      allocateDescriptorSets(device, compact_set_layout_, compact_interface_.set(0), 1);
  compact_pool_ = compact_sets.pool;
  compact_set_ = compact_sets.sets[0];
  const Buffer* color_buffers[] = {&hash_, &requests_};
  writeSet(device, color_set_, color_buffers);
  writeSamplers(device, color_set_, *textures_);
  const Buffer* compact_buffers[] = {&requests_, &asset_draws_, &commands_, &counters_, &instances_};
  writeSet(device, compact_set_, compact_buffers);
  createPipelines();
}

FacadeDetail::~FacadeDetail() {
  VkDevice device = gpu_.device.device;
  vkDestroyPipeline(device, compact_pipeline_, nullptr);
  vkDestroyPipeline(device, depth_pipeline_, nullptr);
  vkDestroyPipeline(device, color_pipeline_, nullptr);
  vkDestroyPipelineLayout(device, compact_layout_, nullptr);
  vkDestroyDescriptorPool(device, pool_, nullptr);
  vkDestroyDescriptorPool(device, compact_pool_, nullptr);
  vkDestroyDescriptorSetLayout(device, color_set_layout_, nullptr);
  vkDestroyDescriptorSetLayout(device, compact_set_layout_, nullptr);
  for (Buffer* b : {&hash_, &requests_, &asset_draws_, &commands_, &counters_, &instances_,
                    &readback_, &vertices_, &indices_})
    if (b->buffer) destroyBuffer(gpu_.allocator, *b);
}

void FacadeDetail::createPipelines() {
  VkDevice device = gpu_.device.device;
  VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout.setLayoutCount = 1;
  layout.pSetLayouts = &compact_set_layout_;
  layout.pushConstantRangeCount = 1;
  layout.pPushConstantRanges = &compact_interface_.push_constants;
  VK_CHECK(vkCreatePipelineLayout(device, &layout, nullptr, &compact_layout_));
  VkComputePipelineCreateInfo compute{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  compute.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  compute.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  compute.stage.module = createShaderModule(device, "facade_detail_compact.comp");
  compute.stage.pName = "main";
  compute.layout = compact_layout_;
  VK_CHECK(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &compute, nullptr, &compact_pipeline_));
  vkDestroyShaderModule(device, compute.stage.module, nullptr);

  GraphicsPipelineDesc desc;
  desc.vertex = createShaderModule(device, "facade_detail.vert");
  desc.layout = gpu_.frame_layout;
  desc.vertex_input.bindings = {{0, sizeof(DetailVertex), VK_VERTEX_INPUT_RATE_VERTEX},
                                {1, sizeof(gpu::DetailInstance), VK_VERTEX_INPUT_RATE_INSTANCE}};
  desc.vertex_input.attributes = {
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(DetailVertex, position)},
      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(DetailVertex, normal)},
      {2, 0, VK_FORMAT_R32_UINT, offsetof(DetailVertex, material)},
      {3, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(gpu::DetailInstance, origin)},
      {4, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(gpu::DetailInstance, along)},
      {5, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(gpu::DetailInstance, colour)}};
  desc.depth_format = gpu_.depth_format;
  // Depth: fragments of recessed parts outside their cell's opening are discarded.
  desc.fragment = createShaderModule(device, "facade_detail_depth.frag");
  desc.depth_compare = VK_COMPARE_OP_GREATER;
  desc.depth_write = true;
  depth_pipeline_ = createGraphicsPipeline(device, desc);
  vkDestroyShaderModule(device, desc.fragment, nullptr);
  desc.fragment = createShaderModule(device, "facade_detail.frag");
  desc.color_format = gpu_.color_format;
  desc.depth_compare = VK_COMPARE_OP_EQUAL;
  desc.depth_write = false;
  color_pipeline_ = createGraphicsPipeline(device, desc);
  vkDestroyShaderModule(device, desc.fragment, nullptr);
  vkDestroyShaderModule(device, desc.vertex, nullptr);
}

void FacadeDetail::setSignAtlas(const ImageRgba8& atlas) {
  textures_->setIcons(atlas);
  writeSamplers(gpu_.device.device, color_set_, *textures_);
}

void FacadeDetail::setAssets(std::span<const DetailMesh* const> assets) {
  // Replacing assets is rare (start-up, reload): the old buffers may still be the target of
  // staged copies, so those finish first.
  if (vertices_.buffer) waitStaging(gpu_.staging, flushStaging(gpu_.staging));
  if (vertices_.buffer) destroyBuffer(gpu_.allocator, vertices_);
  if (indices_.buffer) destroyBuffer(gpu_.allocator, indices_);
  asset_count_ = 0;
  std::vector<DetailVertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<gpu::DetailAssetDraw> draws(gpu::kDetailMaxAssets, gpu::DetailAssetDraw{});
  const auto count = std::min<std::size_t>(assets.size(), gpu::kDetailMaxAssets - 1);
  for (std::size_t i = 0; i < count; ++i) {
    if (!assets[i] || assets[i]->indices.empty()) continue;
    gpu::DetailAssetDraw& d = draws[i + 1];
    d.index_count = uint32_t(assets[i]->indices.size());
    d.first_index = uint32_t(indices.size());
    d.vertex_offset = uint32_t(vertices.size());
    vertices.insert(vertices.end(), assets[i]->vertices.begin(), assets[i]->vertices.end());
    indices.insert(indices.end(), assets[i]->indices.begin(), assets[i]->indices.end());
  }
  if (indices.empty()) {
    textures_->bake(VK_NULL_HANDLE, VK_NULL_HANDLE, {});  // no asset: no far LOD either
    return;
  }
  asset_count_ = uint32_t(count);
  vertices_ = createBuffer(gpu_.allocator, vertices.size() * sizeof(DetailVertex),
                           VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           MemoryUsage::DeviceLocal);
  indices_ = createBuffer(gpu_.allocator, indices.size() * 4,
                          VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                          MemoryUsage::DeviceLocal);
  stageBufferUpload(gpu_.staging, vertices_.buffer, 0, vertices.data(),
                    vertices.size() * sizeof(DetailVertex));
  stageBufferUpload(gpu_.staging, indices_.buffer, 0, indices.data(), indices.size() * 4);
  stageBufferUpload(gpu_.staging, asset_draws_.buffer, 0, draws.data(),
                    draws.size() * sizeof(gpu::DetailAssetDraw));
  // The bake reads the meshes just staged: start-up work, so waiting for them is fine.
  waitStaging(gpu_.staging, flushStaging(gpu_.staging));
  textures_->bake(vertices_.buffer, indices_.buffer, draws);
}

void FacadeDetail::clearRequests(VkCommandBuffer command_buffer) {
  vkCmdFillBuffer(command_buffer, hash_.buffer, 0, VK_WHOLE_SIZE, 0);
  vkCmdFillBuffer(command_buffer, requests_.buffer, 0, sizeof(gpu::DetailRequestHeader), 0);
  vkCmdFillBuffer(command_buffer, counters_.buffer, 0, VK_WHOLE_SIZE, 0);
}

void FacadeDetail::bindForColor(VkCommandBuffer command_buffer, VkPipelineLayout layout) {
  vkCmdBindDescriptorSets(command_buffer, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, gpu::kDetailSet,
                          1, &color_set_, 0, nullptr);
}

void FacadeDetail::compact(VkCommandBuffer command_buffer) {
  vkCmdBindPipeline(command_buffer, VK_PIPELINE_BIND_POINT_COMPUTE, compact_pipeline_);
  vkCmdBindDescriptorSets(command_buffer, VK_PIPELINE_BIND_POINT_COMPUTE, compact_layout_, 0, 1,
                          &compact_set_, 0, nullptr);
  const uint32_t groups = gpu::kDetailMaxInstances / kGroupSize;
  for (uint32_t phase = 0; phase < 3; ++phase) {
    const uint32_t push[2] = {phase, asset_count_};
    vkCmdPushConstants(command_buffer, compact_layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, 8, push);
    vkCmdDispatch(command_buffer, phase == 1 ? 1 : groups, 1, 1);
    if (phase < 2) computeBarrier(command_buffer);
  }
  recordMemoryDependency(command_buffer,
                         VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                         VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                         VK_ACCESS_2_TRANSFER_READ_BIT);
  const VkBufferCopy header{0, 0, sizeof(gpu::DetailRequestHeader)};
  vkCmdCopyBuffer(command_buffer, requests_.buffer, readback_.buffer, 1, &header);
}

void FacadeDetail::draw(VkCommandBuffer command_buffer) {
  if (asset_count_ == 0) return;
  const VkBuffer buffers[] = {vertices_.buffer, instances_.buffer};
  const VkDeviceSize offsets[] = {0, 0};
  vkCmdBindVertexBuffers(command_buffer, 0, 2, buffers, offsets);
  vkCmdBindIndexBuffer(command_buffer, indices_.buffer, 0, VK_INDEX_TYPE_UINT32);
  for (VkPipeline pipeline : {depth_pipeline_, color_pipeline_}) {
    vkCmdBindPipeline(command_buffer, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    // Through a count buffer like every indirect draw (gpu_cull.hpp says why).
    vkCmdDrawIndexedIndirectCount(command_buffer, commands_.buffer, 0, commands_.buffer,
                                  kDrawCountOffset, asset_count_, kCommandWords * 4);
  }
}

uint32_t FacadeDetail::lastRequestCount() const {
  return static_cast<const gpu::DetailRequestHeader*>(readback_.data)->count;
}

}  // namespace polis
