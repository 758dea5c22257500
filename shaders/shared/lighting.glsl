// Outdoor daylight shared by the opaque modules: Lambert sun + hemisphere ambient + distance haze.
// Inputs and output are linear RGB; the sRGB colour target encodes on store.
#ifndef POLIS_LIGHTING_GLSL
#define POLIS_LIGHTING_GLSL

#include "frame_bindings.glsl"

// Haze fades distant surfaces into the sky colour, which hides the ground's far edge.
vec3 applyHaze(vec3 lit, vec3 world_position) {
  float distance_m = distance(world_position, frame.camera_position.xyz);
  float haze = 1.0 - exp(-distance_m * frame.haze_colour.w);
  return mix(lit, frame.haze_colour.rgb, haze);
}

// sun_visibility: share of direct sun reaching the point (1 unshadowed, 0 in shadow);
// ambient_occlusion: share of the sky and ground light reaching it.
vec3 litDaylight(vec3 albedo, vec3 normal, float sun_visibility, float ambient_occlusion) {
  vec3 n = normalize(normal);
  float lambert = max(dot(n, frame.sun_direction.xyz), 0.0) * sun_visibility;
  // Hemisphere ambient: sky light from above, warm bounce from the ground below.
  vec3 ambient = mix(frame.ground_colour.rgb, frame.sky_colour.rgb, n.z * 0.5 + 0.5) *
                 ambient_occlusion;
  return albedo * (frame.sun_colour.rgb * lambert + ambient);
}

vec3 shadeDaylightOccluded(vec3 albedo, vec3 normal, vec3 world_position, float sun_visibility,
                           float ambient_occlusion) {
  return applyHaze(litDaylight(albedo, normal, sun_visibility, ambient_occlusion), world_position);
}

vec3 shadeDaylight(vec3 albedo, vec3 normal, vec3 world_position) {
  return shadeDaylightOccluded(albedo, normal, world_position, 1.0, 1.0);
}

#endif
