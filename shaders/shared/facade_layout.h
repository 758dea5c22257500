// Per-instance input of the facade module (engine/modules/facade_module): one instance per wall
// quad, its 6 vertices made in facade.vert from the corners. Shared by C++ and GLSL.
#ifndef POLIS_SHARED_FACADE_LAYOUT_H
#define POLIS_SHARED_FACADE_LAYOUT_H

#include "types.h"

POLIS_GPU_BEGIN

POLIS_CONSTANT(uint, kFacadeBinding, 0)
POLIS_CONSTANT(uint, kFacadeStartLocation, 0)      // vec4
POLIS_CONSTANT(uint, kFacadeEndLocation, 1)        // vec4
POLIS_CONSTANT(uint, kFacadeColourLocation, 2)     // vec4
POLIS_CONSTANT(uint, kFacadeIdsLocation, 3)        // uvec4
POLIS_CONSTANT(uint, kFacadeEntrancesLocation, 4)  // vec4

// ids.z packing: the wall attributes of grammar/wall_attribute_table.hpp (building class bits
// 0-7, wall material 8-15, shop kind 16-23, the rest free for attributes added there).
// ids.w packing: entrance count | entrance=main mask << 4 | building index << 8.
POLIS_CONSTANT(uint, kFacadeBuildingShift, 8)

struct FacadeInstance {
  vec4 start;      // xyz: wall start at its base (local metres); w: eaves z
  vec4 end;        // xy: wall end; z: width (m); w: height base to eaves (m)
  vec4 colour;     // rgb: linear wall colour; w: storeys
  uvec4 ids;       // x: grammar; y: seed; z, w: packed as above
  vec4 entrances;  // u (m along the wall) of up to 4 entrances, sorted; unused ones -1
};

POLIS_GPU_END

#endif
