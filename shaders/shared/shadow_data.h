// Cascaded sun shadow maps, shared by C++ (engine/shadow_maps, static_asserts in
// engine/shadow_maps.cpp) and GLSL (shared/shadows.glsl). std140: vec4 and mat4 only.
#ifndef POLIS_SHARED_SHADOW_DATA_H
#define POLIS_SHARED_SHADOW_DATA_H

#include "types.h"

POLIS_GPU_BEGIN

// Frame set bindings after the lights' (light_data.h); fragment stage.
POLIS_CONSTANT(uint, kShadowUniformsBinding, 5)  // ShadowUniforms
POLIS_CONSTANT(uint, kShadowMapBinding, 6)       // sampler2DArrayShadow, one layer per cascade

struct ShadowUniforms {
  mat4 cascade_view_proj[4];  // world -> cascade clip (x, y in [-1, 1], reversed depth)
  vec4 split_near;            // view distance (m) where each cascade begins
  vec4 split_far;             // ... and ends; the last cascade ends the shadowed range
  vec4 texel_m;               // world size of one texel per cascade (bias and filter scale)
  vec4 depth_range_m;         // world depth per unit of cascade depth
  // x: cascades this frame (0: no shadows, the sun term unshadowed), y: blend band share of a
  // cascade, z: filter radius in texels (wider under cloud), w: 1 / map size.
  vec4 params;
};

POLIS_GPU_END

#endif
