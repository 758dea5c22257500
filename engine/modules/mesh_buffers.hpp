#pragma once
// Device-local vertex + index buffers of CityVertex triangles, shared by the opaque modules.
#include <cstdint>
#include <span>

#include "city/city_mesh.hpp"
#include "engine/render_module.hpp"
#include "engine/resources.hpp"

namespace polis {

struct MeshBuffers {
  Buffer vertices;
  Buffer indices;
  uint32_t index_count = 0;  // 0: nothing to draw (no buffers created)
};

// Streams both arrays through the staging ring; the frame pipeline waits for the copies.
MeshBuffers uploadMesh(GpuContext& gpu, std::span<const CityVertex> vertices,
                       std::span<const uint32_t> indices);
void destroyMeshBuffers(MemoryAllocator& allocator, MeshBuffers& mesh);

// Binds both buffers and draws every index with one vkCmdDrawIndexed.
void drawMesh(VkCommandBuffer command_buffer, const MeshBuffers& mesh);
// Binds both buffers for drawIndexRange (a no-op for an empty mesh).
void bindMesh(VkCommandBuffer command_buffer, const MeshBuffers& mesh);
// Draws indices [first_index, first_index + index_count) of the bound mesh.
void drawIndexRange(VkCommandBuffer command_buffer, uint32_t first_index, uint32_t index_count);

// Depth, EQUAL-colour and writing-colour pipelines for CityVertex geometry: mesh.vert plus the
// given fragment shader (a file name in shaders/), in the frame layout. depth_bias: see
// GraphicsPipelineDesc::depth_bias (dynamic factors, the same in all three variants).
PassPipelines createCityVertexPipelines(GpuContext& gpu, const char* fragment_shader,
                                        bool depth_bias = false);

}  // namespace polis
