#pragma once
// The engine's geometry inputs: triangle meshes in the local frame, with the index ranges the
// GPU culls one by one (objects), and meshes drawn in ordered layers. Vulkan-free, so that
// the scene runtime can build them; the engine copies what it is given (spans need only stay
// valid during the call that takes them).
#include <cstdint>
#include <glm/vec3.hpp>

#include "shaders/shared/vertex_layout.h"
#include <span>

namespace polis {

// The GPU vertex (shaders/shared/vertex_layout.h): position, normal, colour, facade_uv and the
// per-object index `building` (kNoObject: none).
using MeshVertex = gpu::Vertex;

inline constexpr uint32_t kNoObject = 0xFFFFFFFFu;

// Indices [first_index, first_index + index_count) of a mesh: one object the GPU culls and
// draws by itself (a building, a terrain chunk).
struct MeshRange {
  uint32_t first_index = 0;
  uint32_t index_count = 0;
};

// A triangle list (counter-clockwise seen from outside) and its objects; indices outside
// every range are drawn as objects of their own.
struct MeshInput {
  std::span<const MeshVertex> vertices;
  std::span<const uint32_t> indices;
  std::span<const MeshRange> objects;
};

// A mesh of ground layers lying on the terrain, drawn in the order of its draws (bottom to
// top): each draw's rank orders it in depth above the ones before (ground_layers_module.hpp).
struct LayerDraw {
  uint32_t first_index = 0;
  uint32_t index_count = 0;
  // Stands above the ground (bridges) and so may cast shadows; layers lying on the ground do not.
  bool casts_shadows = false;
};
struct LayeredMeshInput {
  std::span<const MeshVertex> vertices;
  std::span<const uint32_t> indices;
  std::span<const LayerDraw> draws;
  glm::vec3 bounds_min{0};
  glm::vec3 bounds_max{0};
};

}  // namespace polis
