#pragma once
// Device-local vertex + index buffers of MeshVertex triangles, shared by the opaque modules.
#include <cstdint>
#include <span>

#include "engine/input/mesh.hpp"
#include "engine/render_module.hpp"
#include "engine/resources.hpp"

namespace polis {

struct MeshBuffers {
  Buffer vertices;
  Buffer indices;
  uint32_t index_count = 0;  // 0: nothing to draw (no buffers created)
};

// Streams both arrays through the staging ring; the frame pipeline waits for the copies.
MeshBuffers uploadMesh(GpuContext& gpu, std::span<const MeshVertex> vertices,
                       std::span<const uint32_t> indices);
void destroyMeshBuffers(MemoryAllocator& allocator, MeshBuffers& mesh);

// Binds both buffers and draws every index with one vkCmdDrawIndexed.
void drawMesh(VkCommandBuffer command_buffer, const MeshBuffers& mesh);
// Binds both buffers for drawIndexRange (a no-op for an empty mesh).
void bindMesh(VkCommandBuffer command_buffer, const MeshBuffers& mesh);
// Draws indices [first_index, first_index + index_count) of the bound mesh, one instance
// numbered first_instance (gl_InstanceIndex).
void drawIndexRange(VkCommandBuffer command_buffer, uint32_t first_index, uint32_t index_count,
                    uint32_t first_instance = 0);

// How mesh.vert moves MeshVertex geometry towards the camera by the draw's rank
// (gl_InstanceIndex): rank * (constant_per_rank units of the depth format's resolution +
// slope_per_rank times the surface's depth change per pixel), what a rasteriser's depth bias
// does, computed per vertex from its normal. All zero: no lift.
struct RankLift {
  float constant_per_rank = 0;
  float slope_per_rank = 0;
};

// Depth, EQUAL-colour and writing-colour pipelines for MeshVertex geometry: mesh.vert plus the
// given fragment shader (a file name in shaders/), in the frame layout. The lift is the same
// in all three, so the colour pass reproduces the prepass depth exactly.
PassPipelines createCityVertexPipelines(GpuContext& gpu, const char* fragment_shader,
                                        RankLift lift = {});

}  // namespace polis
