#version 450
// Ground: the vertex albedo with a faint 10 m grid that gives a sense of scale and motion,
// antialiased with screen-space derivatives and faded out where it would alias.
#extension GL_GOOGLE_include_directive : require

#include "shared/frame_counters.glsl"
#include "shared/lighting.glsl"

layout(early_fragment_tests) in;

layout(location = 0) in vec3 in_world_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec3 in_colour;

layout(location = 0) out vec4 out_colour;

const float kGridSpacingM = 10.0;
const float kGridDarkening = 0.12;

void main() {
  countShadedFragment();
  vec2 cell = in_world_position.xy / kGridSpacingM;
  vec2 cell_per_pixel = fwidth(cell);
  vec2 distance_px = abs(fract(cell - 0.5) - 0.5) / max(cell_per_pixel, vec2(1e-6));
  float line = 1.0 - min(min(distance_px.x, distance_px.y), 1.0);
  float fade = clamp(1.0 - 4.0 * max(cell_per_pixel.x, cell_per_pixel.y), 0.0, 1.0);
  vec3 albedo = in_colour * (1.0 - kGridDarkening * line * fade);
  out_colour = vec4(tonemap(shadeDaylight(albedo, in_normal, in_world_position)), 1.0);
}
