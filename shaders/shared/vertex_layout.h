// The vertex of every triangle mesh the engine draws (polis::MeshVertex, engine/input/mesh.hpp;
// the city writes its meshes in it, polis::CityVertex), and its input layout, shared by C++
// and GLSL. One definition, so meshes go from the city to the GPU without a copy;
// engine/shader_interface.hpp static_asserts the offsets against the struct.
#ifndef POLIS_SHARED_VERTEX_LAYOUT_H
#define POLIS_SHARED_VERTEX_LAYOUT_H

#include "types.h"

#ifdef __cplusplus
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#endif

POLIS_GPU_BEGIN

POLIS_CONSTANT(uint, kVertexStride, 48)

POLIS_CONSTANT(uint, kVertexPositionLocation, 0)  // vec3 metres, local frame
POLIS_CONSTANT(uint, kVertexNormalLocation, 1)    // vec3 unit, outward
POLIS_CONSTANT(uint, kVertexColourLocation, 2)    // vec3 linear albedo
POLIS_CONSTANT(uint, kVertexFacadeUvLocation, 3)  // vec2 metres along / above the wall base
POLIS_CONSTANT(uint, kVertexBuildingLocation, 4)  // uint index into CityMesh::buildings

POLIS_CONSTANT(uint, kVertexPositionOffset, 0)
POLIS_CONSTANT(uint, kVertexNormalOffset, 12)
POLIS_CONSTANT(uint, kVertexColourOffset, 24)
POLIS_CONSTANT(uint, kVertexFacadeUvOffset, 36)
POLIS_CONSTANT(uint, kVertexBuildingOffset, 44)

#ifdef __cplusplus
struct Vertex {
  glm::vec3 position;   // metres, local frame (x east, y north, z up)
  glm::vec3 normal;     // unit, outward
  glm::vec3 colour;     // linear RGB albedo
  glm::vec2 facade_uv;  // (-1, -1) unless the fragment shader reads it
  uint32_t building;    // the shaders' per-object index (a building's); 0xFFFFFFFF: none
};
static_assert(sizeof(Vertex) == kVertexStride);
#endif

POLIS_GPU_END

#endif
