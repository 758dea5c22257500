#include "environment/sky_model.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace polis {
namespace {

constexpr float kPi = 3.14159265358979f;

// Perez et al. (1993) luminance distribution, in Preetham's form.
float perez(float theta, float gamma, float a, float b, float c, float d, float e) {
  return (1.0f + a * std::exp(b / std::max(std::cos(theta), 0.01f))) *
         (1.0f + c * std::exp(d * gamma) + e * std::cos(gamma) * std::cos(gamma));
}

glm::vec3 xyYToRgb(float x, float y, float Y) {
  if (y <= 1e-6f) return glm::vec3(0);
  const float X = x / y * Y, Z = (1.0f - x - y) / y * Y;
  return glm::vec3(3.2406f * X - 1.5372f * Y - 0.4986f * Z, -0.9689f * X + 1.8758f * Y + 0.0415f * Z,
                   0.0557f * X - 0.2040f * Y + 1.0570f * Z);
}

glm::vec3 aboveHorizon(glm::vec3 d, float min_z) {
  d = glm::length(d) > 0 ? glm::normalize(d) : glm::vec3(0, 0, 1);
  if (d.z < min_z) {
    const glm::vec2 h = glm::length(glm::vec2(d)) > 0 ? glm::normalize(glm::vec2(d)) : glm::vec2(1, 0);
    const float c = std::sqrt(1.0f - min_z * min_z);
    d = glm::vec3(h * c, min_z);
  }
  return d;
}

}  // namespace

float luminance(const glm::vec3& rgb) { return 0.2126f * rgb.r + 0.7152f * rgb.g + 0.0722f * rgb.b; }

PreethamSky makePreethamSky(float turbidity, const glm::vec3& sun_direction) {
  PreethamSky sky;
  const float t = std::clamp(turbidity, 1.7f, 10.0f);
  sky.turbidity = t;
  sky.sun_direction = aboveHorizon(sun_direction, 0.0f);
  const float theta_s = std::acos(std::clamp(sky.sun_direction.z, 0.0f, 1.0f));
  const float chi = (4.0f / 9.0f - t / 120.0f) * (kPi - 2.0f * theta_s);
  const float zenith_Y = std::max((4.0453f * t - 4.9710f) * std::tan(chi) - 0.2155f * t + 2.4192f, 0.0f);
  const float t2 = t * t, th = theta_s, th2 = th * th, th3 = th2 * th;
  const float zenith_x = (0.00166f * th3 - 0.00375f * th2 + 0.00209f * th) * t2 +
                         (-0.02903f * th3 + 0.06377f * th2 - 0.03202f * th + 0.00394f) * t +
                         (0.11693f * th3 - 0.21196f * th2 + 0.06052f * th + 0.25886f);
  const float zenith_y = (0.00275f * th3 - 0.00610f * th2 + 0.00317f * th) * t2 +
                         (-0.04214f * th3 + 0.08970f * th2 - 0.04153f * th + 0.00516f) * t +
                         (0.15346f * th3 - 0.26756f * th2 + 0.06670f * th + 0.26688f);
  sky.zenith = glm::vec3(zenith_x, zenith_y, zenith_Y);
  sky.perez = {glm::vec3(0.1787f * t - 1.4630f, -0.0193f * t - 0.2592f, -0.0167f * t - 0.2608f),
               glm::vec3(-0.3554f * t + 0.4275f, -0.0665f * t + 0.0008f, -0.0950f * t + 0.0092f),
               glm::vec3(-0.0227f * t + 5.3251f, -0.0004f * t + 0.2125f, -0.0079f * t + 0.2102f),
               glm::vec3(0.1206f * t - 2.5771f, -0.0641f * t - 0.8989f, -0.0441f * t - 1.6537f),
               glm::vec3(-0.0670f * t + 0.3703f, -0.0033f * t + 0.0452f, -0.0109f * t + 0.0529f)};
  return sky;
}

glm::vec3 preethamRadiance(const PreethamSky& sky, const glm::vec3& view_direction) {
  const glm::vec3 v = aboveHorizon(view_direction, 0.001f);
  const float theta = std::acos(std::clamp(v.z, 0.0f, 1.0f));
  const float theta_s = std::acos(std::clamp(sky.sun_direction.z, 0.0f, 1.0f));
  const float gamma = std::acos(std::clamp(glm::dot(v, sky.sun_direction), -1.0f, 1.0f));
  glm::vec3 value;
  for (int c = 0; c < 3; ++c) {
    const auto& p = sky.perez;
    const float ratio = perez(theta, gamma, p[0][c], p[1][c], p[2][c], p[3][c], p[4][c]) /
                        perez(0.0f, theta_s, p[0][c], p[1][c], p[2][c], p[3][c], p[4][c]);
    // The zenith vector is (x, y, Y) and the coefficient vectors (Y, x, y).
    value[c] = sky.zenith[(c + 2) % 3] * ratio;
  }
  return glm::max(xyYToRgb(value.y, value.z, value.x), glm::vec3(0));
}

glm::vec3 sunTransmittance(float elevation_deg, float turbidity) {
  if (elevation_deg < -1.0f) return glm::vec3(0);
  // Kasten & Young (1989) relative optical air mass, finite at the horizon.
  const float el = std::max(elevation_deg, -1.0f);
  const float zenith = 90.0f - el;
  const float air_mass =
      1.0f / (std::cos(zenith * kPi / 180.0f) + 0.50572f * std::pow(std::max(96.07995f - zenith, 0.1f), -1.6364f));
  // Angstrom's aerosol law with Preetham's turbidity -> beta; Rayleigh after Leckner.
  const float beta = 0.04608f * std::clamp(turbidity, 1.7f, 10.0f) - 0.04586f;
  const glm::vec3 lambda_um(0.680f, 0.550f, 0.440f);
  glm::vec3 t;
  for (int c = 0; c < 3; ++c) {
    const float rayleigh = 0.008735f * std::pow(lambda_um[c], -4.08f);
    const float aerosol = beta * std::pow(lambda_um[c], -1.3f);
    t[c] = std::exp(-air_mass * (rayleigh + aerosol));
  }
  return t;
}

SkyIrradiance integrateSky(const PreethamSky& sky) {
  // Midpoint rule over the dome: the model is smooth, 12 x 24 cells are within 1 %.
  constexpr int kRings = 12, kSectors = 24;
  glm::vec3 sum(0);
  for (int i = 0; i < kRings; ++i) {
    const float theta = (i + 0.5f) * (kPi / 2) / kRings;
    const float cell = std::sin(theta) * std::cos(theta) * (kPi / 2 / kRings) * (2 * kPi / kSectors);
    for (int j = 0; j < kSectors; ++j) {
      const float phi = (j + 0.5f) * 2 * kPi / kSectors;
      const glm::vec3 d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      sum += preethamRadiance(sky, d) * cell;
    }
  }
  SkyIrradiance result;
  result.illuminance_klx = luminance(sum);
  result.tint = result.illuminance_klx > 0 ? sum / result.illuminance_klx : glm::vec3(1);
  return result;
}

}  // namespace polis
