#version 450
// Facade detail meshes over the cells the colour pass found visible. Positions: asset x across
// the cell, y up it (scaled per instance), z metres out of the wall. Depth is flattened onto the
// wall plane along the view ray and ordered by z (facade_detail.h; protruding parts never lie
// behind their true depth), so recessed parts pass the
// depth test where their own wall is the visible surface and nowhere else matters: fragments
// whose ray enters the wall outside the cell are discarded in the fragment shaders.
#extension GL_GOOGLE_include_directive : require

#include "shared/frame_bindings.glsl"
#include "shared/facade_detail.h"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in uint in_material;
layout(location = 3) in vec4 in_origin;
layout(location = 4) in vec4 in_along;
layout(location = 5) in vec4 in_colour;

layout(location = 0) out vec3 out_world_position;
layout(location = 1) out vec3 out_normal;
layout(location = 2) flat out uint out_material;
layout(location = 3) flat out vec3 out_colour;
layout(location = 4) out vec2 out_opening;  // cell coordinates where the ray meets the wall
layout(location = 5) out float out_out_m;    // metres out of the wall (negative: recessed)
layout(location = 6) flat out uint out_light;  // window light code (shared/window_light.glsl)

invariant gl_Position;

void main() {
  float width = length(in_along.xyz);
  vec3 t = in_along.xyz / width;
  vec3 n = vec3(t.y, -t.x, 0.0);
  vec3 world = in_origin.xyz + in_along.xyz * in_position.x +
               vec3(0.0, 0.0, in_along.w * in_position.y) + n * in_position.z;
  vec3 eye = frame.camera_position.xyz;
  vec3 ray = world - eye;
  float denom = dot(ray, n);
  float s = abs(denom) > 1e-6 ? dot(in_origin.xyz - eye, n) / denom : 1.0;
  vec3 on_wall = eye + ray * s;
  vec4 clip = frame.view_proj * vec4(on_wall, 1.0);
  clip.z *= 1.0 + kDetailDepthBase + kDetailDepthPerMetre * in_position.z;
  if (in_position.z > 0.0) {
    // Protruding parts keep at least their true depth: at a silhouette the ray misses the wall
    // and the plane's depth beyond its edge would hide the part behind whatever stands there.
    // The nearer of the two is monotonic in z along any ray, so the order stays exact.
    vec4 true_clip = frame.view_proj * vec4(world, 1.0);
    bool eye_in_front = dot(eye - in_origin.xyz, n) > 0.0;
    float flattened = s >= 1.0 && eye_in_front ? clip.z / clip.w : 0.0;
    true_clip.z = max(true_clip.z / true_clip.w, flattened) * true_clip.w;
    clip = true_clip;
  }
  gl_Position = clip;
  out_world_position = world;
  // Normals under the cell's non-uniform scale: the inverse transpose, then renormalised.
  out_normal = normalize(t * (in_normal.x / width) +
                         vec3(0.0, 0.0, in_normal.y / max(in_along.w, 1e-4)) + n * in_normal.z);
  out_material = in_material;
  out_colour = in_colour.rgb;
  out_opening = vec2(dot(on_wall - in_origin.xyz, t) / width,
                     (on_wall.z - in_origin.z) / max(in_along.w, 1e-4));
  out_out_m = in_position.z;
  out_light = uint(in_colour.w + 0.5);
}
