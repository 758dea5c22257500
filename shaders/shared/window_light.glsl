// Lit windows at night, shared by the grammar facades and their detail meshes so a window's
// glass glows the same in both. Codes: 0 dark, 1 warm home light, 2 cool office light, 3 shop.
#ifndef POLIS_WINDOW_LIGHT_GLSL
#define POLIS_WINDOW_LIGHT_GLSL

#include "frame_bindings.glsl"

float frameNight() { return uintBitsToFloat(frame.flags.z); }
float frameHour() { return uintBitsToFloat(frame.flags.y); }

// Share of windows lit by local hour: rising through the evening, thinning after midnight.
float windowOccupancy(float hour) {
  if (hour < 6.0) return mix(0.45, 0.06, smoothstep(0.0, 4.0, hour));
  if (hour < 16.0) return 0.1;
  return mix(0.1, 0.7, smoothstep(16.0, 21.5, hour));
}

// `random` in [0, 1) per window; shops light their fronts from dusk until 22:00.
uint windowLightCode(float random, bool shop_front) {
  float night = frameNight();
  if (night <= 0.0) return 0u;
  float hour = frameHour();
  if (shop_front) return (hour >= 15.0 && hour < 22.0 && night > 0.3) ? 3u : 0u;
  if (random >= windowOccupancy(hour) * night) return 0u;
  return fract(random * 7.31) < 0.2 ? 2u : 1u;
}

vec3 windowEmission(uint code) {
  float night = frameNight();
  if (code == 1u) return vec3(1.00, 0.70, 0.40) * 1.4 * night;
  if (code == 2u) return vec3(0.80, 0.88, 1.00) * 1.2 * night;
  if (code == 3u) return vec3(1.20, 1.08, 0.90) * 1.8 * night;
  return vec3(0.0);
}

#endif
