#version 450
// Rain streaks (or snowflakes) in a box around the camera: each is fixed in the world and
// falls with time, wrapped into the box so the camera is always inside the shower. Six
// vertices per streak, a quad a little wider than a pixel along the fall direction.
#extension GL_GOOGLE_include_directive : require

#include "shared/frame_bindings.glsl"
#include "shared/sky_data.h"

layout(set = kSkySet, binding = kSkyUniformsBinding, std140) uniform SkyBlock { SkyUniforms sky; };

layout(location = 0) out vec2 out_streak;  // x across -1..1, y along 0 (top) .. 1 (bottom)
layout(location = 1) out float out_fade;   // thinner with distance

const float kBoxM = 36.0;
const float kRainFallMPerS = 9.0, kSnowFallMPerS = 1.2;
const float kRainStreakM = 0.9, kSnowFlakeM = 0.06;

vec3 hash3(uint n) {
  uvec3 v = uvec3(n, n * 16807u + 1u, n * 48271u + 7u);
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.z; v.y += v.z * v.x; v.z += v.x * v.y;
  v ^= v >> 16u;
  v.x += v.y * v.z; v.y += v.z * v.x; v.z += v.x * v.y;
  return vec3(v) * (1.0 / 4294967296.0);
}

void main() {
  uint streak = uint(gl_VertexIndex) / 6u, corner = uint(gl_VertexIndex) % 6u;
  bool snow = sky.precipitation.y > sky.precipitation.x;
  vec3 seed = hash3(streak);
  float fall = (snow ? kSnowFallMPerS : kRainFallMPerS) * (0.8 + 0.4 * seed.z) * sky.cloud_dark.w;
  vec3 camera = frame.camera_position.xyz;
  vec3 p = seed * kBoxM - vec3(0.0, 0.0, fall);
  p = camera + mod(p - camera, kBoxM) - 0.5 * kBoxM;
  vec3 down = normalize(vec3(0.08, 0.03, -1.0));  // a little wind
  float length_m = snow ? kSnowFlakeM : kRainStreakM;
  vec4 top = frame.view_proj * vec4(p, 1.0);
  vec4 bottom = frame.view_proj * vec4(p + down * length_m, 1.0);

  // Corners: two triangles (0,1,2) (2,1,3) over across x {-1,1} and along y {0,1}.
  const vec2 kCorners[6] = vec2[6](vec2(-1, 0), vec2(1, 0), vec2(-1, 1), vec2(-1, 1), vec2(1, 0), vec2(1, 1));
  vec2 c = kCorners[corner];
  vec4 clip = mix(top, bottom, c.y);
  vec2 screen_dir = bottom.xy / max(bottom.w, 1e-3) - top.xy / max(top.w, 1e-3);
  if (snow || length(screen_dir) < 1e-5) screen_dir = vec2(0.0, 1.0);
  vec2 across = normalize(vec2(-screen_dir.y, screen_dir.x)) * frame.viewport.zw;
  // Flakes grow with nearness only up to a few pixels: one passing the lens would fill the view.
  float width_px = snow ? clamp(0.012 * frame.viewport.y / max(clip.w, 0.5), 1.0, 3.0) : 0.8;
  clip.xy += across * c.x * width_px * clip.w;
  if (snow) clip.xy += vec2(0.0, c.y - 0.5) * width_px * 2.0 * frame.viewport.w * clip.w;
  // Streaks behind the camera or right at it are dropped (w <= near).
  if (top.w < 0.5 || bottom.w < 0.5) clip = vec4(0.0, 0.0, -1.0, 1.0);
  gl_Position = clip;
  out_streak = c;
  // Thinner with distance, and gone right at the camera (no streak across the whole image).
  float distance_m = length(p - camera);
  out_fade = clamp(1.0 - distance_m / (0.6 * kBoxM), 0.0, 1.0) * smoothstep(1.0, 2.5, distance_m);
}
