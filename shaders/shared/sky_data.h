// The sky pass's and the weather pass's uniforms (set 1 of their pipelines), shared by C++
// (engine/modules/atmosphere_module.cpp static_asserts the layout) and GLSL. std140: vec4/mat4 only.
// Colours are pre-exposed linear RGB (environment/atmosphere.hpp).
#ifndef POLIS_SHARED_SKY_DATA_H
#define POLIS_SHARED_SKY_DATA_H

#include "types.h"

POLIS_GPU_BEGIN

POLIS_CONSTANT(uint, kSkySet, 1)
POLIS_CONSTANT(uint, kSkyUniformsBinding, 0)

struct SkyUniforms {
  mat4 inverse_view_proj;  // clip -> world, for the view ray of each pixel
  // Preetham: radiance (Y, x, y) = zenith_over_f0 * F(theta, gamma), F from perez[0..4] (A..E).
  vec4 perez[5];           // xyz: the coefficient for (Y, x, y)
  vec4 zenith_over_f0;     // xyz: zenith (Y, x, y) / F(0, theta_sun); w: day sky scale
  vec4 model_sun;          // xyz: the model's sun (never below the horizon); w: disc cos radius
  vec4 sun;                // xyz: true direction towards the sun; w: sun elevation, degrees
  vec4 sun_disc;           // rgb: disc radiance
  vec4 moon;               // xyz: direction towards the moon; w: lit fraction
  vec4 moon_disc;          // rgb: radiance of the fully lit disc
  vec4 twilight_tint;      // rgb
  vec4 night_sky;          // rgb: zenith radiance at night; w: fog 0..1
  vec4 cloud_lit;          // rgb: thin sunlit cloud; w: cloud cover 0..1
  vec4 cloud_dark;         // rgb: thick cloud base; w: time in seconds
  vec4 haze;               // rgb: the frame's haze colour; w: unused
  vec4 precipitation;      // x: rain 0..1, y: snow 0..1, z: streaks drawn, w: wetness
  vec4 ground;             // rgb: the ground's albedo; w: its height, metres (ground_module)
};

POLIS_GPU_END

#endif
