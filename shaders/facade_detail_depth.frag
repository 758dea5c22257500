#version 450
// Detail depth: only the discard of parts hidden inside the wall (see facade_detail.vert).
#extension GL_GOOGLE_include_directive : require

#include "shared/facade_detail_clip.glsl"

// Declared to match facade_detail.vert's outputs (validation flags unconsumed ones).
layout(location = 0) in vec3 in_world_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) flat in uint in_material;
layout(location = 3) flat in vec3 in_colour;
layout(location = 4) in vec2 in_opening;
layout(location = 5) in float in_out_m;
layout(location = 6) flat in uint in_light;

void main() {
  if (outsideOpening(in_opening, in_out_m)) discard;
}
