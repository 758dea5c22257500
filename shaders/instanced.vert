#version 450
// CityVertex models (normalised: base at the origin, 1 m tall, Z-up) drawn once per instance.
// The depth prepass and the colour pass both run this shader, so depth is bit-identical.
#extension GL_GOOGLE_include_directive : require

#include "shared/frame_bindings.glsl"
#include "shared/instance_layout.h"
#include "shared/vertex_layout.h"

layout(location = kVertexPositionLocation) in vec3 in_position;
layout(location = kVertexNormalLocation) in vec3 in_normal;
layout(location = kVertexColourLocation) in vec3 in_colour;
layout(location = kInstancePlacementLocation) in vec4 in_placement;
layout(location = kInstanceShapeLocation) in vec4 in_shape;

layout(location = 0) out vec3 out_world_position;
layout(location = 1) out vec3 out_normal;
layout(location = 2) out vec3 out_colour;

invariant gl_Position;

void main() {
  vec3 scale = vec3(in_shape.x, in_shape.x, in_placement.w);
  float c = cos(in_shape.y), s = sin(in_shape.y);
  mat2 rotation = mat2(c, s, -s, c);
  // Pitch (nose up) about the model's Y axis, before it turns about Z: 0 for all but vehicles.
  float cp = cos(in_shape.z), sp = sin(in_shape.z);
  mat2 pitch = mat2(cp, sp, -sp, cp);
  vec3 scaled = in_position * scale;
  scaled.xz = pitch * scaled.xz;
  vec3 world = vec3(rotation * scaled.xy, scaled.z) + in_placement.xyz;
  // Non-uniform scale: normals transform by the inverse scale, then pitch and rotate.
  vec3 n = in_normal / scale;
  n.xz = pitch * n.xz;
  gl_Position = frame.view_proj * vec4(world, 1.0);
  out_world_position = world;
  out_normal = normalize(vec3(rotation * n.xy, n.z));
  out_colour = in_colour;
}
