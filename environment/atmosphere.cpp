#include "environment/atmosphere.hpp"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace polis {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kDegPerRad = 180.0f / kPi;
// Solar illuminance above the atmosphere (klx) and full moon's (klx, ~0.27 lx).
constexpr float kSunIlluminanceKlx = 127.0f;
constexpr float kFullMoonIlluminanceKlx = 2.7e-4f;
// Moonlit sky radiance per klx of moonlight, as the clear day sky's zenith per klx of sun.
constexpr float kSkyPerIlluminance = 0.065f;
// City glow on a moonless night (kcd/m^2, 10 mcd/m^2: a light-polluted city sky).
constexpr float kCityGlowKcd = 1e-5f;
// Exposure k = kExposureKey * adaptation^-p (adaptation in kcd/m^2): a camera would fully adapt
// (p = 1), eyes do not, so dusk and night stay darker than day. p is 0.6 from daylight down to
// 1 kcd/m^2 (the dusk sky is darker than the day's) and 0.8 below it (rods take over, a moonlit
// street is still seen); at noon a white wall in the sun maps to about 1.2.
constexpr float kExposureKey = 0.25f;
constexpr float kDayAdaptation = 0.6f;
constexpr float kNightAdaptation = 0.8f;
constexpr float kDarkestAdaptationKcd = 2e-5f;  // a moonless night is not amplified further
// Drawn discs: twice the real 0.27 deg radius so they stay visible in small images.
constexpr float kDiscRadiusRad = 0.0094f;
constexpr float kMaxDiscExposed = 40.0f;
constexpr float kGroundAlbedo = 0.18f;

float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

glm::vec3 unit(const glm::vec3& v, const glm::vec3& fallback) {
  return glm::length(v) > 0 ? glm::normalize(v) : fallback;
}

glm::vec3 chroma(const glm::vec3& rgb) {
  const float l = luminance(rgb);
  return l > 0 ? rgb / l : glm::vec3(1);
}

// Scale on the Preetham sky by the sun's elevation. The model overestimates the sky with the sun
// low (about 11 klx on the ground at sunset against ~1 klx measured), so it fades to 0.15 over
// the last 12 deg; below the horizon the sky dims by measured twilight illuminance: 0.7 decades
// to -3 deg, 1.7 more to -6 (end of civil twilight, ~3 lx), 0.43 per degree after (-12 deg: ~10 mlx).
float skyFading(float sun_el) {
  if (sun_el >= 0.0f) return 0.15f + 0.85f * smoothstep(0.0f, 12.0f, sun_el);
  const float el = std::max(sun_el, -20.0f);
  float decades = 0.25f * std::max(el, -3.0f);
  if (el < -3.0f) decades -= 0.57f * (std::min(-el, 6.0f) - 3.0f);
  if (el < -6.0f) decades -= 0.43f * (-el - 6.0f);
  return 0.15f * std::pow(10.0f, decades);
}

}  // namespace

glm::vec3 clearSkyExposed(const AtmosphereLook& look, const glm::vec3& direction) {
  const glm::vec3 d = unit(direction, glm::vec3(0, 0, 1));
  const float up = std::max(d.z, 0.0f);
  // Night sky: brighter towards the horizon (longer path through the lit air).
  const glm::vec3 night = look.night_sky * (0.6f + 0.9f * (1.0f - up));
  const glm::vec3 tint = glm::mix(glm::vec3(1), look.twilight_tint, std::sqrt(up));  // sky.frag
  return preethamRadiance(look.sky, d) * look.day_sky_scale * tint + night;
}

AtmosphereLook computeAtmosphereLook(const AtmosphereState& state, const glm::vec3& view_forward) {
  AtmosphereLook look;
  const Weather& w = state.weather;
  look.weather = w;
  look.time_s = state.time_s;
  const glm::vec3 sun = unit(state.sun_direction, glm::vec3(0, 0, 1));
  const glm::vec3 moon = unit(state.moon_direction, glm::vec3(0, 0, -1));
  look.sun_direction = sun;
  look.moon_direction = moon;
  const float sun_el = std::asin(std::clamp(sun.z, -1.0f, 1.0f)) * kDegPerRad;
  const float moon_el = std::asin(std::clamp(moon.z, -1.0f, 1.0f)) * kDegPerRad;
  look.sun_elevation_deg = sun_el;
  look.moon_elevation_deg = moon_el;
  look.moon_illuminated = std::clamp(state.moon_illuminated, 0.0f, 1.0f);
  look.night = smoothstep(6.0f, -6.0f, sun_el);

  look.sky = makePreethamSky(w.turbidity, sun);
  const float twilight = skyFading(sun_el);
  const glm::vec3 sun_t = sunTransmittance(sun_el, w.turbidity);
  const float sun_n = kSunIlluminanceKlx * luminance(sun_t) * smoothstep(-1.0f, 1.0f, sun_el);
  const SkyIrradiance sky_dome = integrateSky(look.sky);
  const float sky_clear = sky_dome.illuminance_klx * twilight;

  const glm::vec3 moon_t = sunTransmittance(moon_el, w.turbidity);
  const float moon_n = kFullMoonIlluminanceKlx * std::pow(look.moon_illuminated, 1.5f) *
                       luminance(moon_t) * smoothstep(-1.0f, 1.0f, moon_el);
  const float night_sky_kcd = moon_n * kSkyPerIlluminance + kCityGlowKcd;
  const float night_sky_klx = night_sky_kcd * kPi * 0.8f;

  // Kasten & Czeplak (1980): global light under cloud cover c is (1 - 0.75 c^3.4) of clear;
  // rain and snow clouds are thicker still.
  const float c = std::clamp(w.cloud_cover, 0.0f, 1.0f);
  const float thickness = (w.rain_intensity > 0 || w.snow_intensity > 0) ? 0.55f : 1.0f;
  const float direct_h = (sun_n * std::max(sun.z, 0.0f) + moon_n * std::max(moon.z, 0.0f));
  const float global_clear = direct_h + sky_clear + night_sky_klx;
  const float global = global_clear * (1.0f - 0.75f * std::pow(c, 3.4f)) * thickness;
  const float vis = std::clamp(w.sun_visibility, 0.0f, 1.0f);
  const float diffuse = std::max(global - direct_h * vis, (sky_clear + night_sky_klx) * (1.0f - c));

  // What a metering camera sees on average: walls and ground get about half the normal sun.
  const float adaptation = std::max((0.5f * sun_n + moon_n) * vis / kPi + diffuse / kPi, kDarkestAdaptationKcd);
  const float k =
      kExposureKey * std::pow(adaptation, adaptation >= 1.0f ? -kDayAdaptation : -kNightAdaptation);
  look.exposure = k;

  // The key light: the sun, or the moon once the sun is below the horizon and the moon up.
  const bool moonlit = sun_el < -1.0f && moon_el > 0.0f;
  look.light_direction = moonlit ? moon : sun;
  // Moonlight looks bluish to dark-adapted eyes (Purkinje shift).
  const glm::vec3 moon_tint = chroma(glm::vec3(0.50f, 0.68f, 1.0f));
  look.light_colour = moonlit ? moon_n * vis / kPi * k * chroma(moon_t) * moon_tint
                              : sun_n * vis / kPi * k * chroma(sun_t);

  const glm::vec3 night_tint = chroma(glm::vec3(0.45f, 0.6f, 1.0f));
  const glm::vec3 clear_tint = glm::mix(sky_dome.tint, night_tint, look.night);
  const glm::vec3 cloud_tint = glm::mix(chroma(glm::vec3(0.95f, 0.98f, 1.0f)), night_tint, look.night);
  look.sky_ambient = diffuse / kPi * k * glm::mix(clear_tint, cloud_tint, c);
  look.ground_ambient = kGroundAlbedo * (direct_h * vis + diffuse) / kPi * k *
                        chroma(glm::vec3(1.0f, 0.85f, 0.7f));

  look.day_sky_scale = k * twilight;
  // From a few degrees above the horizon to the end of civil twilight the zenith deepens to
  // the ozone blue of the "blue hour" (Preetham's model has no ozone and stays grey there).
  const float blue_hour = std::clamp((4.0f - sun_el) / 10.0f, 0.0f, 1.0f);
  look.twilight_tint = glm::mix(glm::vec3(1), glm::vec3(0.40f, 0.64f, 1.50f), blue_hour * blue_hour * (3.0f - 2.0f * blue_hour));
  look.night_sky = k * night_sky_kcd * night_tint;
  const float disc_solid_angle = kPi * kDiscRadiusRad * kDiscRadiusRad;
  look.sun_disc = std::min(sun_n * vis / disc_solid_angle * k, kMaxDiscExposed) * chroma(sun_t);
  // Full moon ~2.5 kcd/m^2; phase is drawn by lighting the disc from the sun's side.
  look.moon_disc = std::min(2.5f * luminance(moon_t) * k * (moon_el > -1.0f ? 1.0f : 0.0f), 6.0f) *
                   chroma(glm::vec3(0.9f, 0.93f, 1.0f));
  look.cloud_cover = c;
  const glm::vec3 sun_chroma = chroma(sun_t);
  look.cloud_lit = k * (0.5f * sun_n * vis * sun_chroma + diffuse * glm::mix(cloud_tint, clear_tint, 0.3f)) / kPi;
  // The base of a thick cloud: the CIE overcast zenith is ~0.41 of the horizontal illuminance.
  look.cloud_dark = k * 0.41f * global * cloud_tint;
  look.fog = std::clamp((w.haze_per_metre - 1.2e-4f) / 2.0e-3f, 0.0f, 1.0f);
  look.haze_per_metre = w.haze_per_metre;

  // Haze: the sky 2 deg above the horizon straight ahead, under its clouds, in its fog.
  glm::vec2 ahead(view_forward.x, view_forward.y);
  ahead = glm::length(ahead) > 1e-4f ? glm::normalize(ahead) : glm::vec2(0, 1);
  const glm::vec3 horizon(ahead * std::cos(2.0f / kDegPerRad), std::sin(2.0f / kDegPerRad));
  const glm::vec3 clear_horizon = clearSkyExposed(look, horizon);
  const glm::vec3 cloudy_horizon = glm::mix(clear_horizon, look.cloud_dark, c * c);
  const glm::vec3 fog_colour = k * 0.75f * global / kPi * cloud_tint;
  look.haze_colour = glm::mix(cloudy_horizon, fog_colour, look.fog);
  return look;
}

}  // namespace polis
