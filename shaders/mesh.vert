#version 450
// CityVertex geometry (buildings, ground). The depth prepass and the colour pass both run this
// shader so that depth is bit-identical and the colour pass can test EQUAL.
#extension GL_GOOGLE_include_directive : require

#include "shared/frame_bindings.glsl"
#include "shared/vertex_layout.h"

layout(location = kVertexPositionLocation) in vec3 in_position;
layout(location = kVertexNormalLocation) in vec3 in_normal;
layout(location = kVertexColourLocation) in vec3 in_colour;
layout(location = kVertexFacadeUvLocation) in vec2 in_facade_uv;
layout(location = kVertexBuildingLocation) in uint in_building;

layout(location = 0) out vec3 out_world_position;
layout(location = 1) out vec3 out_normal;
layout(location = 2) out vec3 out_colour;

// invariant: the same math must give the same bits in every pipeline using this shader.
invariant gl_Position;

void main() {
  gl_Position = frame.view_proj * vec4(in_position, 1.0);
  out_world_position = in_position;
  out_normal = in_normal;
  out_colour = in_colour;
}
