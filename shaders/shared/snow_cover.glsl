// Lying snow (frame.weather.y, environment/weather.hpp): included by lighting.glsl, applied to
// the albedo of every module's daylight shading while the cover is above 0. Snow settles on
// faces that look up: flat ground and roofs go white, walls stay as they are except for a
// dusting on ledges; at its edges it thins out in drifts rather than along a straight line.
// Uses wet_surface.glsl's value noise (lighting.glsl includes that first).
#ifndef POLIS_SNOW_COVER_GLSL
#define POLIS_SNOW_COVER_GLSL

const vec3 kSnowAlbedo = vec3(0.82, 0.84, 0.88);  // old, trodden snow; fresh is ~0.9
const float kSnowDriftCellM = 3.0;

// 0..1: the share of snow on the surface at p with unit normal n under `cover`.
float snowAmount(vec3 p, vec3 n, float cover) {
  float facing_up = smoothstep(0.35, 0.8, n.z);  // roofs of 35 degrees and less hold it
  if (facing_up <= 0.0) return 0.0;
  // Thin cover leaves bare patches; they close as the cover grows.
  float drift = wetNoise(p.xy / kSnowDriftCellM) * 0.6 + wetNoise(p.xy / (kSnowDriftCellM * 0.3)) * 0.4;
  float patches = smoothstep(1.0 - cover * 1.2, 1.1 - cover * 1.2 + 0.2, drift + 0.1);
  return facing_up * mix(patches, 1.0, smoothstep(0.7, 1.0, cover));
}

vec3 snowCovered(vec3 albedo, vec3 n, vec3 p, float cover) {
  return mix(albedo, kSnowAlbedo, snowAmount(p, n, cover));
}

#endif
