// Outdoor daylight shared by the opaque modules: Lambert sun + hemisphere ambient + distance haze.
// Inputs and output are linear RGB; the sRGB colour target encodes on store.
#ifndef POLIS_LIGHTING_GLSL
#define POLIS_LIGHTING_GLSL

#include "frame_bindings.glsl"

vec3 shadeDaylight(vec3 albedo, vec3 normal, vec3 world_position) {
  vec3 n = normalize(normal);
  float lambert = max(dot(n, frame.sun_direction.xyz), 0.0);
  // Hemisphere ambient: sky light from above, warm bounce from the ground below.
  vec3 ambient = mix(frame.ground_colour.rgb, frame.sky_colour.rgb, n.z * 0.5 + 0.5);
  vec3 lit = albedo * (frame.sun_colour.rgb * lambert + ambient);
  // Haze fades distant surfaces into the sky colour, which hides the ground's far edge.
  float distance_m = distance(world_position, frame.camera_position.xyz);
  float haze = 1.0 - exp(-distance_m * frame.haze_colour.w);
  return mix(lit, frame.haze_colour.rgb, haze);
}

#endif
