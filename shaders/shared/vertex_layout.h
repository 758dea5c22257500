// Vertex input layout of polis::MeshVertex (engine/input/mesh.hpp), shared by C++ and GLSL.
// engine/shader_interface.hpp static_asserts these offsets against the C++ struct.
#ifndef POLIS_SHARED_VERTEX_LAYOUT_H
#define POLIS_SHARED_VERTEX_LAYOUT_H

#include "types.h"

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

POLIS_GPU_END

#endif
