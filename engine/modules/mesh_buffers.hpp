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

// Depth, EQUAL-colour and writing-colour pipelines for CityVertex geometry: mesh.vert plus the
// given fragment shader (a file name in shaders/), in the frame layout.
PassPipelines createCityVertexPipelines(GpuContext& gpu, const char* fragment_shader);

}  // namespace polis
