#include "engine/modules/mesh_buffers.hpp"

#include <cstddef>

#include "engine/device.hpp"
#include "engine/staging.hpp"
#include "engine/vk_check.hpp"

namespace polis {

MeshBuffers uploadMesh(GpuContext& gpu, std::span<const MeshVertex> vertices,
                       std::span<const uint32_t> indices) {
  MeshBuffers mesh;
  if (vertices.empty() || indices.empty()) return mesh;
  mesh.vertices = createBuffer(gpu.allocator, vertices.size_bytes(),
                               VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               MemoryUsage::DeviceLocal);
  try {
    mesh.indices = createBuffer(gpu.allocator, indices.size_bytes(),
                                VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                MemoryUsage::DeviceLocal);
  } catch (const GpuMemoryExhausted&) {
    destroyBuffer(gpu.allocator, mesh.vertices);  // nothing staged into it yet
    throw;
  }
  stageBufferUpload(gpu.staging, mesh.vertices.buffer, 0, vertices.data(), vertices.size_bytes());
  stageBufferUpload(gpu.staging, mesh.indices.buffer, 0, indices.data(), indices.size_bytes());
  mesh.index_count = static_cast<uint32_t>(indices.size());
  return mesh;
}

void destroyMeshBuffers(MemoryAllocator& allocator, MeshBuffers& mesh) {
  if (mesh.vertices.buffer) destroyBuffer(allocator, mesh.vertices);
  if (mesh.indices.buffer) destroyBuffer(allocator, mesh.indices);
  mesh = {};
}

void bindMesh(VkCommandBuffer command_buffer, const MeshBuffers& mesh) {
  if (mesh.index_count == 0) return;
  const VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(command_buffer, 0, 1, &mesh.vertices.buffer, &offset);
  vkCmdBindIndexBuffer(command_buffer, mesh.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
}

void drawIndexRange(VkCommandBuffer command_buffer, uint32_t first_index, uint32_t index_count,
                    uint32_t first_instance) {
  if (index_count > 0)
    vkCmdDrawIndexed(command_buffer, index_count, 1, first_index, 0, first_instance);
}

void drawMesh(VkCommandBuffer command_buffer, const MeshBuffers& mesh) {
  if (mesh.index_count == 0) return;
  bindMesh(command_buffer, mesh);
  vkCmdDrawIndexed(command_buffer, mesh.index_count, 1, 0, 0, 0);
}

PassPipelines createCityVertexPipelines(GpuContext& gpu, const char* fragment_shader,
                                        RankLift lift) {
  VkDevice device = gpu.device.device;
  GraphicsPipelineDesc desc;
  desc.vertex = createShaderModule(device, "mesh.vert");
  desc.fragment = createShaderModule(device, fragment_shader);
  desc.layout = gpu.frame_layout;
  desc.vertex_input = cityVertexInput();
  desc.color_format = gpu.color_format;
  desc.depth_format = gpu.depth_format;
  const VkSpecializationMapEntry entries[] = {
      {0, offsetof(RankLift, constant_per_rank), sizeof(float)},
      {1, offsetof(RankLift, slope_per_rank), sizeof(float)}};
  const VkSpecializationInfo specialization{2, entries, sizeof(RankLift), &lift};
  desc.vertex_specialization = &specialization;
  PassPipelines pipelines = createPassPipelines(device, desc);
  // Pipelines keep what they need; the modules are only inputs to creation.
  vkDestroyShaderModule(device, desc.vertex, nullptr);
  vkDestroyShaderModule(device, desc.fragment, nullptr);
  return pipelines;
}

}  // namespace polis
