#version 450
// The core is the lamp's diffuser, saturated towards white as it outshines its colour; the
// halo falls off with the square of the distance from the core. Blended over the scene with
// the depth test on and no depth write; through the same tone curve as every colour shader.
#extension GL_GOOGLE_include_directive : require

#include "shared/tonemap.glsl"

layout(location = 0) in vec2 in_corner;
layout(location = 1) in vec3 in_colour;
layout(location = 2) in float in_core;
layout(location = 3) in float in_strength;

layout(location = 0) out vec4 out_colour;

void main() {
  float r = length(in_corner);
  if (r >= 1.0) discard;
  float core = 1.0 - smoothstep(in_core * 0.6, in_core, r);
  float halo = 0.35 * pow(max(1.0 - r, 0.0), 2.0) * in_core / max(r, in_core);
  float alpha = clamp(core + halo, 0.0, 1.0) * in_strength;
  vec3 colour = mix(in_colour, vec3(1.0), 0.6 * core);
  out_colour = vec4(tonemap(colour), alpha);
}
