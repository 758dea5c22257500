// Per-frame uniforms, shared by C++ (engine/shader_interface.hpp static_asserts the layout) and GLSL.
// std140: only vec4 and mat4 members, so C++ and GLSL agree without padding rules.
#ifndef POLIS_SHARED_FRAME_DATA_H
#define POLIS_SHARED_FRAME_DATA_H

#include "types.h"

POLIS_GPU_BEGIN

// Descriptor set 0 is the frame set, common to every render module's pipeline layout.
POLIS_CONSTANT(uint, kFrameSet, 0)
POLIS_CONSTANT(uint, kFrameUniformsBinding, 0)
POLIS_CONSTANT(uint, kFrameCountersBinding, 1)  // fragment stage only

// FrameUniforms::flags.x bits.
POLIS_CONSTANT(uint, kFrameFlagCountFragments, 1)  // colour shaders count what they shade
// Facade shaders write the grammar's terminal id instead of a colour: red = id & 255,
// green = id >> 8, as sRGB bytes (the shader pre-decodes them so the target stores them exactly).
POLIS_CONSTANT(uint, kFrameFlagFacadeTerminals, 2)

struct FrameUniforms {
  mat4 view_proj;        // world (local ENU metres) -> Vulkan clip, reversed-Z, infinite far
  vec4 camera_position;  // xyz world metres, w unused
  vec4 sun_direction;    // xyz unit vector towards the sun, w unused
  vec4 sun_colour;       // rgb linear irradiance of the sun, w unused
  vec4 sky_colour;       // rgb linear ambient arriving from straight above
  vec4 ground_colour;    // rgb linear ambient bounced from below
  vec4 haze_colour;      // rgb linear colour distant surfaces fade to; w: extinction per metre
  vec4 viewport;         // width, height, 1/width, 1/height in pixels
  uvec4 flags;           // x: kFrameFlag* bits; y: local hour, z: night 0..1 (float bits)
  // Clustered lights (light_data.h, shared/clusters.glsl).
  mat4 view;             // world -> view: camera looks down -z, x right, y up
  vec4 projection;       // x: P[0][0] (focal / aspect), y: focal, z: near metres,
                         // w: depth slices per unit of ln(distance / near)
  uvec4 clusters;        // x, y: screen tiles; z: depth slices; w: max lights per cluster
  uvec4 lights;          // x: lights in the buffer; y: kLightMode*; z, w unused
  // Weather for surface shading (environment/weather.hpp): x wetness 0..1, y snow cover
  // 0..1, z snowfall 0..1, w the exposure the colours above were multiplied by (1 without
  // atmosphere).
  vec4 weather;
};

// Written by the colour pass, read back per frame (std430).
struct FrameCounters {
  uint shaded_fragments;  // colour-pass fragment shader invocations that were not helpers
  // Grammar facades: evaluations of the facade grammar; flat walls: wall fragments shaded
  // (the visible wall pixels), so the two modes measured alike give evaluations per pixel.
  uint facade_evaluations;
  // Detail proxy volumes (facade_proxy.frag): fragments that ran, grammar evaluations they made.
  uint proxy_fragments;
  uint proxy_evaluations;
};

POLIS_GPU_END

#endif
