#version 450
// Proxy volumes for facade detail that sticks out of its wall (balconies, cornices): the wall
// extruded by the deepest protruding asset, five faces (front, sides, top, bottom; the wall
// itself is the sixth). Drawn in the colour pass with the prepass depth, writes off: a proxy
// fragment that survives is a view ray entering the slab in front of the wall where nothing
// hides it, and runtime/facade_proxy.frag asks for the cells that ray passes through. The CPU
// sends only walls near enough whose slab crosses the image edge (FacadeModule::gatherProxies);
// the exact tests here drop the rest of its conservative boxes' selection.
#extension GL_GOOGLE_include_directive : require

#include "shared/frame_bindings.glsl"
#include "shared/facade_layout.h"

layout(location = kFacadeStartLocation) in vec4 in_start;
layout(location = kFacadeEndLocation) in vec4 in_end;
layout(location = kFacadeColourLocation) in vec4 in_colour;
layout(location = kFacadeIdsLocation) in uvec4 in_ids;
layout(location = kFacadeEntrancesLocation) in vec4 in_entrances;

// Specialisation constants, so the facade pipeline layout stays compatible with the frame's.
layout(constant_id = 0) const float kProxyDepthM = 1.0;  // how far the slab reaches out
layout(constant_id = 1) const float kProxyLodM = 100.0;  // farthest LOD of a protruding asset

#define POLIS_FACADE_VERTEX
#include "shared/facade_inputs.glsl"

// (u, v, out) corners of each face, counter-clockwise seen from outside the slab, in the
// right-handed facade frame (along the wall, up, out of the wall).
const vec3 kCorners[30] = vec3[](
    vec3(0, 0, 1), vec3(1, 0, 1), vec3(1, 1, 1), vec3(0, 0, 1), vec3(1, 1, 1), vec3(0, 1, 1),
    vec3(1, 0, 1), vec3(1, 0, 0), vec3(1, 1, 0), vec3(1, 0, 1), vec3(1, 1, 0), vec3(1, 1, 1),
    vec3(0, 0, 0), vec3(0, 0, 1), vec3(0, 1, 1), vec3(0, 0, 0), vec3(0, 1, 1), vec3(0, 1, 0),
    vec3(0, 1, 1), vec3(1, 1, 1), vec3(1, 1, 0), vec3(0, 1, 1), vec3(1, 1, 0), vec3(0, 1, 0),
    vec3(0, 0, 0), vec3(1, 0, 0), vec3(1, 0, 1), vec3(0, 0, 0), vec3(1, 0, 1), vec3(0, 0, 1));

void main() {
  // The CPU tested axis-aligned boxes; the slab itself may still be beyond reach.
  vec2 along = normalize(in_end.xy - in_start.xy);
  vec3 eye = frame.camera_position.xyz;
  float u = clamp(dot(eye.xy - in_start.xy, along), 0.0, in_end.z);
  vec3 nearest = vec3(in_start.xy + along * u, clamp(eye.z, in_start.z, in_start.w));
  if (distance(eye, nearest) > kProxyLodM + kProxyDepthM) {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    return;
  }
  vec3 n = vec3(along.y, -along.x, 0.0);
  // A slab wholly inside the image adds nothing: every wall point under it is on screen, and
  // its pixels ask for their cells themselves.
  bool inside = true;
  for (int k = 0; k < 8 && inside; ++k) {
    vec3 corner = vec3(bool(k & 1) ? in_end.xy : in_start.xy,
                       bool(k & 2) ? in_start.w : in_start.z) + n * (bool(k & 4) ? kProxyDepthM : 0.0);
    vec4 clip = frame.view_proj * vec4(corner, 1.0);
    inside = clip.w > 0.0 && all(lessThan(abs(clip.xy), vec2(clip.w)));
  }
  if (inside) {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    return;
  }
  vec3 c = kCorners[gl_VertexIndex % 30];
  vec3 base = vec3(c.x == 0.0 ? in_start.xy : in_end.xy, c.y == 0.0 ? in_start.z : in_start.w);
  vec3 world = base + n * (c.z * kProxyDepthM);
  gl_Position = frame.view_proj * vec4(world, 1.0);

  io_world_position = world;
  io_facade_uv = c.xy * in_end.zw;
  io_normal = n;
  io_colour = in_colour;
  io_size = in_end.zw;
  io_ids = in_ids;
  io_entrances = in_entrances;
  io_facade = uint(gl_InstanceIndex);
  io_start = in_start.xyz;
}
