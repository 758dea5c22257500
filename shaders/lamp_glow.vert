#version 450
// Lamp heads seen at night: a sprite facing the camera at each lit head, the bright core the
// size of the lamp's diffuser and a halo around it that widens in haze (light scattered by
// fog and rain droplets). Never smaller than a couple of pixels, so distant lamps along a
// street stay a steady row of points instead of flickering in and out between pixels.
#extension GL_GOOGLE_include_directive : require

#include "shared/frame_bindings.glsl"
#include "shared/lamp_glow.h"

layout(location = kLampGlowPositionLocation) in vec4 in_position_radius;
layout(location = kLampGlowColourLocation) in vec4 in_colour;

layout(location = 0) out vec2 out_corner;     // -1..1 across the sprite
layout(location = 1) out vec3 out_colour;
layout(location = 2) out float out_core;      // the core's share of the sprite's radius
layout(location = 3) out float out_strength;  // what the haze between lets through

const vec2 kCorners[6] = vec2[](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));
const float kMinCorePixels = 1.5;

void main() {
  vec3 centre = in_position_radius.xyz;
  float core_m = in_position_radius.w;
  vec3 to_eye = frame.camera_position.xyz - centre;
  float distance_m = max(length(to_eye), 0.01);
  vec3 view = to_eye / distance_m;
  // Metres a pixel spans at that distance (vertical field of view from the projection).
  float pixel_m = 2.0 * distance_m / (frame.projection.y * frame.viewport.y);
  core_m = max(core_m, kMinCorePixels * pixel_m);
  float extinction = frame.haze_colour.w;
  // A clear night shows a small halo; fog and rain spread it over metres.
  float halo_m = core_m * 3.0 + clamp(extinction * 4000.0, 0.0, 3.0);
  vec3 right = normalize(cross(vec3(0.0, 0.0, 1.0), view));
  if (abs(view.z) > 0.999) right = vec3(1.0, 0.0, 0.0);
  vec3 up = cross(view, right);
  vec2 c = kCorners[gl_VertexIndex % 6];
  // Pulled towards the eye by the halo's radius: the lamp's own housing must not cut it.
  vec3 world = centre + view * min(halo_m, distance_m * 0.5) + (right * c.x + up * c.y) * halo_m;
  gl_Position = frame.view_proj * vec4(world, 1.0);
  out_corner = c;
  out_colour = in_colour.rgb;
  out_core = core_m / halo_m;
  out_strength = exp(-distance_m * extinction);
}
