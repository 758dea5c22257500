// Display mapping of the final colour: every colour shader writes tonemap(linear) into the
// sRGB target (there is no HDR target and post pass: a forward pipeline writes the display
// value directly, so blended rain composes over mapped colour). engine/tonemap.hpp mirrors it
// on the CPU (the clear colour) and tests/unit/engine/tonemap.cpp checks both agree.
//
// The highlight compression of Khronos PBR Neutral (2024): channels stay exactly as they are
// while the largest is below 0.76 (so mid tones and base colours are untouched), above it the
// peak rolls off smoothly towards 1 and is desaturated towards white the more it was
// compressed, so a bright sky, the sun's disc or a sunlit white wall no longer clip to a flat
// or hue-shifted colour. Neutral's 0.04 black offset is left out: it removes a Fresnel floor
// our Lambert daylight model never adds, and would darken night and shadow tones.
#ifndef POLIS_TONEMAP_GLSL
#define POLIS_TONEMAP_GLSL

const float kTonemapStart = 0.76;        // Neutral: 0.8 - 0.04
const float kTonemapDesaturation = 0.15;

vec3 tonemap(vec3 colour) {
  colour = max(colour, vec3(0.0));
  float peak = max(colour.r, max(colour.g, colour.b));
  if (peak < kTonemapStart) return colour;
  const float d = 1.0 - kTonemapStart;
  float new_peak = 1.0 - d * d / (peak + d - kTonemapStart);
  colour *= new_peak / peak;
  float g = 1.0 - 1.0 / (kTonemapDesaturation * (peak - new_peak) + 1.0);
  return mix(colour, vec3(new_peak), g);
}

#endif
