#version 450
// Wall quads straight from their facade frames: one instance per wall, six vertices from its two
// corners (no vertex buffer). The prepass and every colour pass run this shader, so depth is
// bit-identical and the colour pass can test EQUAL; the corners are selected, never computed,
// so they equal the roof's eave vertices to the last bit.
#extension GL_GOOGLE_include_directive : require

#include "shared/frame_bindings.glsl"
#include "shared/facade_layout.h"

layout(location = kFacadeStartLocation) in vec4 in_start;
layout(location = kFacadeEndLocation) in vec4 in_end;
layout(location = kFacadeColourLocation) in vec4 in_colour;
layout(location = kFacadeIdsLocation) in uvec4 in_ids;
layout(location = kFacadeEntrancesLocation) in vec4 in_entrances;

#define POLIS_FACADE_VERTEX
#include "shared/facade_inputs.glsl"

invariant gl_Position;

// Two counter-clockwise triangles seen from outside (the wall's right side).
const vec2 kCorners[6] = vec2[](vec2(0, 0), vec2(1, 0), vec2(1, 1), vec2(0, 0), vec2(1, 1), vec2(0, 1));

void main() {
  vec2 corner = kCorners[gl_VertexIndex % 6];
  vec3 world = vec3(corner.x == 0.0 ? in_start.xy : in_end.xy,
                    corner.y == 0.0 ? in_start.z : in_start.w);
  gl_Position = frame.view_proj * vec4(world, 1.0);
  vec2 along = normalize(in_end.xy - in_start.xy);
  io_world_position = world;
  io_facade_uv = corner * in_end.zw;
  io_normal = vec3(along.y, -along.x, 0.0);
  io_colour = in_colour;
  io_size = in_end.zw;
  io_ids = in_ids;
  io_entrances = in_entrances;
  io_facade = uint(gl_InstanceIndex);
  io_start = in_start.xyz;
}
