#include "engine/light_clusters.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>

#include "engine/barriers.hpp"
#include "engine/device.hpp"
#include "engine/fatal.hpp"
#include "engine/pipeline.hpp"
#include "engine/vk_check.hpp"

namespace polis {
namespace {

constexpr float kDegToRad = 3.14159265f / 180.0f;
constexpr uint32_t kMaxClusters = 1u << 20;  // 16x9x24 is 3,456; a limit against typos

}  // namespace

gpu::GpuLight toGpuLight(const Light& light) {
  gpu::GpuLight g{};
  g.position_range = glm::vec4(light.position, std::max(light.range_m, 0.01f));
  const bool spot = light.spot_outer_deg < 90.0f;
  const float outer = spot ? std::cos(std::max(light.spot_outer_deg, 0.5f) * kDegToRad) : -2.0f;
  const float inner =
      spot ? std::cos(std::clamp(light.spot_inner_deg, 0.0f, light.spot_outer_deg) * kDegToRad) : -2.0f;
  g.colour_inner = glm::vec4(light.colour * light.intensity, inner);
  const float length = glm::length(light.direction);
  const glm::vec3 axis = length > 0 ? light.direction / length : glm::vec3(0, 0, -1);
  g.direction_outer = glm::vec4(axis, outer);
  return g;
}

bool parseLightMode(std::string_view text, LightMode& mode) {
  if (text == "clustered") mode = LightMode::Clustered;
  else if (text == "brute") mode = LightMode::Brute;
  else if (text == "off") mode = LightMode::Off;
  else return false;
  return true;
}

std::string_view lightModeName(LightMode mode) {
  switch (mode) {
    case LightMode::Clustered: return "clustered";
    case LightMode::Brute: return "brute";
    case LightMode::Off: return "off";
  }
  return "?";
}

LightClusters::LightClusters(const Device& device, MemoryAllocator& allocator,
                             VkPipelineLayout frame_layout)
    : device_(device), allocator_(allocator), layout_(frame_layout) {
  VkComputePipelineCreateInfo compute{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  compute.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  compute.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  compute.stage.module = createShaderModule(device.device, "light_clusters.comp");
  compute.stage.pName = "main";
  compute.layout = layout_;
  VK_CHECK(vkCreateComputePipelines(device.device, VK_NULL_HANDLE, 1, &compute, nullptr, &pipeline_));
  vkDestroyShaderModule(device.device, compute.stage.module, nullptr);
  // Descriptors need a buffer even with no lights.
  light_capacity_ = 64;
  lights_ = createBuffer(allocator_, light_capacity_ * sizeof(gpu::GpuLight),
                         VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::Upload);
  ensureGrid(grid_);
}

LightClusters::~LightClusters() {
  vkDestroyPipeline(device_.device, pipeline_, nullptr);
  destroyBuffer(allocator_, lights_);
  destroyBuffer(allocator_, glows_);
  destroyClusterBuffers();
}

void LightClusters::destroyClusterBuffers() {
  destroyBuffer(allocator_, counts_);
  destroyBuffer(allocator_, indices_);
  if (counts_readback_.buffer) destroyBuffer(allocator_, counts_readback_);
  if (indices_readback_.buffer) destroyBuffer(allocator_, indices_readback_);
}

void LightClusters::setLights(std::span<const Light> lights, LightSwitch on) {
  scene_lights_.assign(lights.begin(), lights.end());
  on_ = std::move(on);
  selection_valid_ = false;
}

void LightClusters::setExtraLights(std::span<const Light> lights) {
  extra_.assign(lights.begin(), lights.end());
  selection_valid_ = false;
}

uint32_t LightClusters::select(float night, float local_hour, int weekday) {
  if (selection_valid_ && night == last_night_ && local_hour == last_hour_ && weekday == last_weekday_)
    return uint32_t(selected_.size());
  selected_.clear();
  glow_selected_.clear();
  auto take = [&](const Light& light) {
    selected_.push_back(toGpuLight(light));
    if (light.glow_radius_m > 0)
      glow_selected_.push_back({glm::vec4(light.position, light.glow_radius_m), glm::vec4(light.colour, 1.0f)});
  };
  for (std::size_t i = 0; i < scene_lights_.size(); ++i)
    if (!on_ || on_(i, night, local_hour, weekday)) take(scene_lights_[i]);
  for (const Light& light : extra_) take(light);
  if (glow_selected_.size() > glow_capacity_) {
    destroyBuffer(allocator_, glows_);  // no frame in flight between renders
    glow_capacity_ = std::max(glow_selected_.size(), glow_capacity_ * 2);
    glows_ = createBuffer(allocator_, glow_capacity_ * sizeof(gpu::LampGlow), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                          MemoryUsage::Upload);
  }
  if (!glow_selected_.empty())
    std::memcpy(glows_.data, glow_selected_.data(), glow_selected_.size() * sizeof(gpu::LampGlow));
  if (selected_.size() > light_capacity_) {
    // No frame is in flight between renders, so the old buffer may go now.
    destroyBuffer(allocator_, lights_);
    light_capacity_ = std::max(selected_.size(), light_capacity_ * 2);
    lights_ = createBuffer(allocator_, light_capacity_ * sizeof(gpu::GpuLight),
                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::Upload);
    descriptors_stale_ = true;
  }
  if (!selected_.empty())
    std::memcpy(lights_.data, selected_.data(), selected_.size() * sizeof(gpu::GpuLight));
  selection_valid_ = true;
  last_night_ = night, last_hour_ = local_hour, last_weekday_ = weekday;
  return uint32_t(selected_.size());
}

void LightClusters::ensureGrid(const ClusterGrid& grid) {
  ENGINE_REQUIRE(grid.tiles_x >= 1 && grid.tiles_y >= 1 && grid.slices >= 1 &&
                     grid.max_lights_per_cluster >= 1 &&
                     uint64_t(grid.tiles_x) * grid.tiles_y * grid.slices <= kMaxClusters,
                 "LightClusters: cluster grid out of range");
  const uint32_t clusters = grid.tiles_x * grid.tiles_y * grid.slices;
  if (counts_.buffer && clusters == cluster_count_ &&
      grid.max_lights_per_cluster == grid_.max_lights_per_cluster) {
    grid_ = grid;
    return;
  }
  if (counts_.buffer) destroyClusterBuffers();
  grid_ = grid;
  cluster_count_ = clusters;
  const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                   VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
  counts_ = createBuffer(allocator_, VkDeviceSize(clusters) * 4, usage, MemoryUsage::DeviceLocal);
  indices_ = createBuffer(allocator_, VkDeviceSize(clusters) * grid.max_lights_per_cluster * 4, usage,
                          MemoryUsage::DeviceLocal);
  descriptors_stale_ = true;
}

void LightClusters::updateDescriptors(VkDescriptorSet frame_set, bool force) {
  if (!descriptors_stale_ && !force) return;
  const VkDescriptorBufferInfo infos[3] = {{lights_.buffer, 0, VK_WHOLE_SIZE},
                                           {counts_.buffer, 0, VK_WHOLE_SIZE},
                                           {indices_.buffer, 0, VK_WHOLE_SIZE}};
  const uint32_t bindings[3] = {gpu::kLightsBinding, gpu::kClusterCountsBinding,
                                gpu::kClusterIndicesBinding};
  VkWriteDescriptorSet writes[3];
  for (int i = 0; i < 3; ++i) {
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = frame_set;
    writes[i].dstBinding = bindings[i];
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[i].pBufferInfo = &infos[i];
  }
  vkUpdateDescriptorSets(device_.device, 3, writes, 0, nullptr);
  descriptors_stale_ = false;
}

void LightClusters::recordBuild(VkCommandBuffer command_buffer, VkDescriptorSet frame_set,
                                uint32_t count) {
  // The previous frame's fragment reads finished (frames are synchronous); only the fill
  // must land before the atomics.
  vkCmdFillBuffer(command_buffer, counts_.buffer, 0, VK_WHOLE_SIZE, 0);
  recordMemoryDependency(command_buffer, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                         VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                         VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  if (count > 0) {
    vkCmdBindPipeline(command_buffer, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
    vkCmdBindDescriptorSets(command_buffer, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1,
                            &frame_set, 0, nullptr);
    vkCmdDispatch(command_buffer, (count + gpu::kClusterBuildGroupSize - 1) / gpu::kClusterBuildGroupSize,
                  1, 1);
  }
}

void LightClusters::recordReadback(VkCommandBuffer command_buffer) {
  if (!counts_readback_.buffer || counts_readback_.size != counts_.size) {
    if (counts_readback_.buffer) destroyBuffer(allocator_, counts_readback_);
    if (indices_readback_.buffer) destroyBuffer(allocator_, indices_readback_);
    counts_readback_ = createBuffer(allocator_, counts_.size, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                    MemoryUsage::Readback);
    indices_readback_ = createBuffer(allocator_, indices_.size, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                     MemoryUsage::Readback);
  }
  const VkBufferCopy counts{0, 0, counts_.size}, indices{0, 0, indices_.size};
  vkCmdCopyBuffer(command_buffer, counts_.buffer, counts_readback_.buffer, 1, &counts);
  vkCmdCopyBuffer(command_buffer, indices_.buffer, indices_readback_.buffer, 1, &indices);
}

ClusterReadback LightClusters::readback() const {
  ClusterReadback out;
  out.grid = grid_;
  if (!counts_readback_.data) return out;
  const auto* counts = static_cast<const uint32_t*>(counts_readback_.data);
  const auto* indices = static_cast<const uint32_t*>(indices_readback_.data);
  out.counts.assign(counts, counts + cluster_count_);
  out.indices.assign(indices, indices + std::size_t(cluster_count_) * grid_.max_lights_per_cluster);
  out.overflowed = uint32_t(std::count_if(out.counts.begin(), out.counts.end(), [&](uint32_t c) {
    return c > grid_.max_lights_per_cluster;
  }));
  return out;
}

}  // namespace polis
