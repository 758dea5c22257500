// Facade detail meshes (Krecklau et al. 2013): the colour pass asks for a mesh per visible
// cell, a compute pass compacts the requests into indirect draws, the detail pass draws them.
// Shared by C++ (engine/modules/facade_detail) and GLSL.
#ifndef POLIS_SHARED_FACADE_DETAIL_H
#define POLIS_SHARED_FACADE_DETAIL_H

#include "types.h"

POLIS_GPU_BEGIN

// Set 1 of the facade colour pipelines (fragment stage).
POLIS_CONSTANT(uint, kDetailSet, 1)
POLIS_CONSTANT(uint, kDetailHashBinding, 0)      // uint slots[kDetailHashSlots]
POLIS_CONSTANT(uint, kDetailRequestsBinding, 1)  // DetailRequestHeader + DetailInstance[]
POLIS_CONSTANT(uint, kDetailBakeBinding, 2)      // sampler2DArray: far LOD of each asset
POLIS_CONSTANT(uint, kDetailIconsBinding, 3)     // sampler2D: shop sign icons

// Baked far LOD (engine/modules/facade_textures.hpp): texels per side and mip levels, and the
// coverage channels by material group.
POLIS_CONSTANT(uint, kDetailBakeSize, 128)
POLIS_CONSTANT(uint, kDetailBakeMips, 8)
// r: frames (light paint); g: wood and doors; b: stone (sills, cornices); a: metal (railings).

// Open addressing with a handful of probes: twice the instances keeps probe chains short.
POLIS_CONSTANT(uint, kDetailHashSlots, 131072)
// A 1280x720 view of Aachen's old town asks for ~5k; the cap bounds the buffers (3 MiB).
POLIS_CONSTANT(uint, kDetailMaxInstances, 65536)
POLIS_CONSTANT(uint, kDetailMaxAssets, 16)  // asset ids 1..15; 0 is "no asset"

// Detail depth is the wall plane's depth along the same ray, scaled towards the eye by
// 1 + base + per_metre * (metres out of the wall): parts nearer the eye along a ray entering
// the wall are always further out, so this orders the mesh exactly and keeps it in front of its
// own wall, yet behind anything a few centimetres in front of the wall.
POLIS_CONSTANT(float, kDetailDepthBase, 0.0004)
POLIS_CONSTANT(float, kDetailDepthPerMetre, 0.0003)

// grammar::Material values (static_asserts in engine/modules/facade_detail.cpp).
POLIS_CONSTANT(uint, kDetailMaterialWall, 0)
POLIS_CONSTANT(uint, kDetailMaterialPlaster, 1)
POLIS_CONSTANT(uint, kDetailMaterialBrick, 2)
POLIS_CONSTANT(uint, kDetailMaterialStone, 3)
POLIS_CONSTANT(uint, kDetailMaterialConcrete, 4)
POLIS_CONSTANT(uint, kDetailMaterialGlass, 5)
POLIS_CONSTANT(uint, kDetailMaterialFrame, 6)
POLIS_CONSTANT(uint, kDetailMaterialWood, 7)
POLIS_CONSTANT(uint, kDetailMaterialMetal, 8)
POLIS_CONSTANT(uint, kDetailMaterialDoor, 9)
POLIS_CONSTANT(uint, kDetailMaterialSign, 10)

struct DetailInstance {
  vec4 origin;  // xyz: where asset point (0, 0, 0) goes (on the wall plane); w: asset id
  vec4 along;   // xyz: world vector of asset x = 1 (wall direction x cell width); w: metres per y
  vec4 colour;  // rgb: the wall's linear colour; w unused
};

struct DetailRequestHeader {
  uint count;  // requests made; those past kDetailMaxInstances were dropped
  uint unused0;
  uint unused2;
  uint unused1;
};

// Per asset, where its triangles are in the shared asset buffers.
struct DetailAssetDraw {
  uint index_count;
  uint first_index;
  uint vertex_offset;
  uint unused;
};

POLIS_GPU_END

#endif
