// Local lights and their clusters (clustered Forward+), shared by C++ (engine/light_clusters,
// static_asserts in engine/shader_interface.cpp) and GLSL (shared/clusters.glsl).
#ifndef POLIS_SHARED_LIGHT_DATA_H
#define POLIS_SHARED_LIGHT_DATA_H

#include "types.h"

POLIS_GPU_BEGIN

// Frame set bindings after kFrameCountersBinding (frame_data.h); fragment and compute stages.
POLIS_CONSTANT(uint, kLightsBinding, 2)          // GpuLight[FrameUniforms::lights.x]
POLIS_CONSTANT(uint, kClusterCountsBinding, 3)   // uint per cluster: lights touching it
POLIS_CONSTANT(uint, kClusterIndicesBinding, 4)  // uint[clusters * max]: light indices

// FrameUniforms::lights.y
POLIS_CONSTANT(uint, kLightModeOff, 0)
POLIS_CONSTANT(uint, kLightModeClustered, 1)
POLIS_CONSTANT(uint, kLightModeBrute, 2)  // every pixel loops over every light (comparison)

POLIS_CONSTANT(uint, kClusterBuildGroupSize, 64)  // lights per workgroup of the build pass

// std430, 48 bytes. A point light has direction.w <= -1.
struct GpuLight {
  vec4 position_range;    // xyz world metres, w range in metres (> 0)
  vec4 colour_inner;      // rgb linear colour * intensity, w cos(spot inner half angle)
  vec4 direction_outer;   // xyz unit spot axis, w cos(spot outer half angle), <= -1: point
};

POLIS_GPU_END

#endif
