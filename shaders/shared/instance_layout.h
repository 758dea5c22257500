// Per-instance vertex input of the instanced-mesh module (engine/modules/instanced_module),
// shared by C++ and GLSL; binding 1 beside the CityVertex binding 0, input rate instance.
#ifndef POLIS_SHARED_INSTANCE_LAYOUT_H
#define POLIS_SHARED_INSTANCE_LAYOUT_H

#include "types.h"

POLIS_GPU_BEGIN

POLIS_CONSTANT(uint, kInstanceBinding, 1)
POLIS_CONSTANT(uint, kInstancePlacementLocation, 5)  // vec4: xyz base position (m), w height (m)
POLIS_CONSTANT(uint, kInstanceShapeLocation, 6)      // vec4: x horizontal scale (m), y rotation
                                                     // about +Z (rad), zw unused

struct InstanceData {
  vec4 placement;
  vec4 shape;
};

POLIS_GPU_END

#endif
