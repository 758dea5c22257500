#pragma once
// Preetham, Shirley & Smits (1999), "A Practical Analytic Model for Daylight": clear-sky
// radiance from turbidity and the sun's direction, and the sun's colour through the air.
// Units: luminance in kcd/m^2, colours linear sRGB (Rec. 709 primaries, D65 white).
#include <array>
#include <glm/vec3.hpp>

namespace polis {

struct PreethamSky {
  float turbidity = 2.5f;
  glm::vec3 sun_direction{0, 0, 1};  // ENU unit vector; the model's sun, never below the horizon
  glm::vec3 zenith{0};               // x, y chromaticity and Y (kcd/m^2) straight up
  // Perez coefficients A..E, each for (Y, x, y).
  std::array<glm::vec3, 5> perez{};
};

// turbidity in [1.7, 10] (clamped). The model holds for the sun above the horizon; below it the
// sun is put on the horizon (twilight is scaled in atmosphere.hpp).
PreethamSky makePreethamSky(float turbidity, const glm::vec3& sun_direction);

// Radiance towards the viewer from `view_direction` (ENU, need not be normalised; below the
// horizon it is taken at the horizon), linear sRGB in kcd/m^2.
glm::vec3 preethamRadiance(const PreethamSky& sky, const glm::vec3& view_direction);

// Share of sunlight reaching the ground per channel (Rayleigh + aerosol after Preetham's
// appendix, Kasten-Young air mass); 0 below -1 deg.
glm::vec3 sunTransmittance(float elevation_deg, float turbidity);

// Horizontal illuminance (klx) from the whole sky dome and its mean colour (luminance 1).
struct SkyIrradiance {
  float illuminance_klx = 0;
  glm::vec3 tint{1};
};
SkyIrradiance integrateSky(const PreethamSky& sky);

// Rec. 709 relative luminance of a linear colour.
float luminance(const glm::vec3& rgb);

}  // namespace polis
