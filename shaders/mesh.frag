#version 450
// Per-vertex albedo under daylight: buildings, terrain, ground layers. Runs after the depth
// prepass with depth EQUAL.
#extension GL_GOOGLE_include_directive : require

#include "shared/frame_counters.glsl"
#include "shared/lighting.glsl"

// Early tests make "each visible pixel is shaded once" a guarantee, not an optimisation.
layout(early_fragment_tests) in;

layout(location = 0) in vec3 in_world_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec3 in_colour;

layout(location = 0) out vec4 out_colour;

void main() {
  countShadedFragment();
  out_colour = vec4(tonemap(shadeDaylight(in_colour, in_normal, in_world_position)), 1.0);
}
