#pragma once
// From sun, moon and weather to what a frame needs: the key light, ambient, haze and the sky
// pass's parameters, all pre-exposed (multiplied by the exposure), so shaders that write the
// value straight into the colour target need no change for day, dusk or night.
#include <glm/vec3.hpp>

#include "environment/sky_model.hpp"
#include "environment/weather.hpp"

namespace polis {

struct AtmosphereState {
  glm::vec3 sun_direction{0.4f, -0.5f, 0.75f};  // ENU, towards the sun; normalised inside
  glm::vec3 moon_direction{0, 0, -1};           // ENU, towards the moon
  float moon_illuminated = 0;                   // lit fraction of the disc, 0..1
  Weather weather;
  float time_s = 0;  // drifts clouds and rain between frames; any origin
};

// Linear sRGB; "exposed" values are display values (1 = white), the rest physical.
struct AtmosphereLook {
  glm::vec3 light_direction{0, 0, 1};  // the sun, or the moon once the sun is down
  glm::vec3 light_colour{0};           // exposed irradiance factor (albedo * this * cos)
  glm::vec3 sky_ambient{0};            // exposed ambient from above
  glm::vec3 ground_ambient{0};         // exposed ambient bounced from below
  glm::vec3 haze_colour{0};            // exposed: the sky near the horizon ahead
  float haze_per_metre = 0;
  float exposure = 1;       // display value per kcd/m^2 of radiance
  float night = 0;          // 0 with the sun above +6 deg .. 1 below -6 deg
  float sun_elevation_deg = 0;
  float moon_elevation_deg = 0;
  float moon_illuminated = 0;
  glm::vec3 sun_direction{0, 0, 1};
  glm::vec3 moon_direction{0, 0, -1};
  // The sky pass (sky_radiance.glsl mirrors skyRadianceExposed).
  PreethamSky sky;
  float day_sky_scale = 0;         // exposure x twilight fading of the Preetham sky
  glm::vec3 twilight_tint{1};      // the blue of deep twilight (ozone absorption)
  glm::vec3 night_sky{0};          // exposed zenith radiance at night (moonlight, city glow)
  glm::vec3 sun_disc{0};           // exposed disc radiance, 0 below the horizon
  glm::vec3 moon_disc{0};          // exposed, for the fully lit disc
  glm::vec3 cloud_lit{0};          // exposed radiance of thin, sunlit cloud
  glm::vec3 cloud_dark{0};         // exposed radiance of a thick cloud base
  float cloud_cover = 0;
  float fog = 0;                   // 0..1: how far the horizon haze climbs into the sky
  Weather weather;
  float time_s = 0;
};

// view_forward: the camera's forward direction (ENU), for the haze colour.
AtmosphereLook computeAtmosphereLook(const AtmosphereState& state, const glm::vec3& view_forward);

// Exposed radiance of the cloudless sky towards `direction` (no discs, no clouds), as the sky
// pass draws it before clouds and fog.
glm::vec3 clearSkyExposed(const AtmosphereLook& look, const glm::vec3& direction);

}  // namespace polis
