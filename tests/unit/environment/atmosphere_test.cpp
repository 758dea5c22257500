// Sky model, sun colour, exposure and weather states: properties that must hold for any
// plausible sky, and the model's published zenith values.
#include "environment/atmosphere.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>

#include "environment/celestial.hpp"

namespace polis {
namespace {

glm::vec3 sunAt(double elevation_deg, double azimuth_deg = 180.0) {
  return directionEnu({azimuth_deg, elevation_deg});
}

AtmosphereLook lookAt(double elevation_deg, WeatherState state = WeatherState::Sunny,
                      double moon_elevation_deg = -30.0, float moon_lit = 0.0f) {
  AtmosphereState s;
  s.sun_direction = sunAt(elevation_deg);
  s.moon_direction = sunAt(moon_elevation_deg, 0.0);
  s.moon_illuminated = moon_lit;
  s.weather = weatherFor(state);
  return computeAtmosphereLook(s, glm::vec3(0, 1, 0));
}

// Preetham et al. 1999, eq. A.2: zenith luminance at turbidity 2 with the sun at the zenith
// angle 60 deg is (4.0453*2 - 4.9710) tan(chi) - 0.2155*2 + 2.4192 kcd/m^2.
TEST(Sky, ZenithLuminanceFollowsPreetham) {
  const PreethamSky sky = makePreethamSky(2.0f, sunAt(30.0));
  const float chi = (4.0f / 9.0f - 2.0f / 120.0f) * (3.14159265f - 2.0f * 3.14159265f / 3.0f);
  EXPECT_NEAR(sky.zenith.z, (4.0453f * 2 - 4.9710f) * std::tan(chi) - 0.2155f * 2 + 2.4192f, 1e-4f);
  // Clear sky: blue at the zenith, brighter towards the horizon, brightest near the sun.
  const glm::vec3 zenith = preethamRadiance(sky, {0, 0, 1});
  EXPECT_GT(zenith.b, zenith.r);
  EXPECT_NEAR(luminance(zenith), sky.zenith.z, 0.02f * sky.zenith.z);
  const glm::vec3 near_sun = preethamRadiance(sky, sunAt(32.0));
  const glm::vec3 away = preethamRadiance(sky, sunAt(30.0, 0.0));
  EXPECT_GT(luminance(near_sun), 3.0f * luminance(away));
}

TEST(Sky, SunReddensTowardsTheHorizon) {
  const glm::vec3 noon = sunTransmittance(60.0f, 2.5f), low = sunTransmittance(3.0f, 2.5f);
  EXPECT_GT(noon.b, 0.4f);
  EXPECT_LT(low.g, 0.5f * noon.g);
  EXPECT_GT(low.r / low.b, 3.0f * noon.r / noon.b);
  EXPECT_EQ(sunTransmittance(-5.0f, 2.5f), glm::vec3(0));
  // Hazier air lets less through.
  EXPECT_LT(sunTransmittance(30.0f, 8.0f).g, sunTransmittance(30.0f, 2.0f).g);
}

TEST(Atmosphere, NoonMatchesTheDefaultDaylightLook) {
  const AtmosphereLook noon = lookAt(60.0);
  // The hand-tuned defaults (engine/scene_look.hpp): sun ~1.1, ambient from above ~0.35.
  EXPECT_NEAR(luminance(noon.light_colour), 1.1f, 0.25f);
  EXPECT_NEAR(luminance(noon.sky_ambient), 0.35f, 0.15f);
  EXPECT_GT(noon.sky_ambient.b, noon.sky_ambient.r);
  EXPECT_EQ(noon.night, 0.0f);
  EXPECT_GT(luminance(noon.sun_disc), 10.0f);
}

// The blue hour: overhead the sky is a deep blue (ozone), not grey, while the horizon under the
// set sun keeps its warm glow.
TEST(Atmosphere, DuskZenithIsBlueAndItsHorizonWarm) {
  const AtmosphereLook dusk = lookAt(-3.0);
  const glm::vec3 zenith = clearSkyExposed(dusk, glm::vec3(0, 0, 1));
  EXPECT_GT(zenith.b, 1.8f * zenith.r);
  EXPECT_GT(zenith.b, 1.2f * zenith.g);
  const glm::vec3 towards_sun = glm::normalize(glm::vec3(dusk.sun_direction.x, dusk.sun_direction.y, 0.02f));
  const glm::vec3 glow = clearSkyExposed(dusk, towards_sun);
  EXPECT_GT(glow.r, glow.b);
  // Bluer overhead than the clear noon sky (whose blue Preetham gives without ozone).
  const glm::vec3 noon_zenith = clearSkyExposed(lookAt(45.0), glm::vec3(0, 0, 1));
  EXPECT_GT(zenith.b / zenith.g, noon_zenith.b / noon_zenith.g);
}

TEST(Atmosphere, DayDuskNightOrdering) {
  const AtmosphereLook day = lookAt(45.0), dusk = lookAt(-3.0), night = lookAt(-25.0);
  const glm::vec3 up(0, 0.3f, 0.95f);
  const float sky_day = luminance(clearSkyExposed(day, up));
  const float sky_dusk = luminance(clearSkyExposed(dusk, up));
  const float sky_night = luminance(clearSkyExposed(night, up));
  EXPECT_GT(sky_day, 2.0f * sky_dusk);
  EXPECT_GT(sky_dusk, 2.0f * sky_night);
  EXPECT_GT(sky_night, 0.0f);  // dark blue, not black
  EXPECT_GT(clearSkyExposed(night, up).b, clearSkyExposed(night, up).r);
  EXPECT_GT(luminance(day.sky_ambient), luminance(dusk.sky_ambient));
  EXPECT_GT(luminance(dusk.sky_ambient), luminance(night.sky_ambient));
  EXPECT_NEAR(dusk.night, 0.84375f, 1e-4f);  // smoothstep(6, -6, -3)
  EXPECT_EQ(night.night, 1.0f);
  EXPECT_EQ(luminance(night.sun_disc), 0.0f);
  EXPECT_EQ(luminance(night.light_colour), 0.0f);  // no moon up
  // Exposure opens up as light fades, but not all the way: night stays darker.
  EXPECT_GT(night.exposure, 100.0f * day.exposure);
}

TEST(Atmosphere, MoonlightAtNight) {
  const AtmosphereLook moonless = lookAt(-30.0), moonlit = lookAt(-30.0, WeatherState::Sunny, 40.0, 1.0f);
  EXPECT_GT(luminance(moonlit.light_colour), 0.02f);
  EXPECT_GT(moonlit.light_colour.b, moonlit.light_colour.r);  // bluish to night eyes
  EXPECT_GT(moonlit.light_direction.z, 0.5f);
  EXPECT_GT(luminance(moonlit.moon_disc), 0.5f);
  // The moon lights the street more than the city glow alone (the exposure closes a little).
  EXPECT_GT(luminance(moonlit.light_colour + moonlit.sky_ambient), 2.0f * luminance(moonless.sky_ambient));
  EXPECT_LT(moonlit.exposure, moonless.exposure);
}

TEST(Atmosphere, WeatherStatesDiffer) {
  const AtmosphereLook sunny = lookAt(40.0), cloudy = lookAt(40.0, WeatherState::PartlyCloudy),
                       overcast = lookAt(40.0, WeatherState::Overcast),
                       rain = lookAt(40.0, WeatherState::Rain), fog = lookAt(40.0, WeatherState::Fog);
  // Overcast: a dimmed sun, the ambient share raised.
  EXPECT_LT(luminance(overcast.light_colour), 0.25f * luminance(sunny.light_colour));
  EXPECT_GT(luminance(overcast.sky_ambient) / luminance(overcast.light_colour),
            5.0f * luminance(sunny.sky_ambient) / luminance(sunny.light_colour));
  EXPECT_LT(cloudy.cloud_cover, overcast.cloud_cover);
  EXPECT_GT(cloudy.cloud_cover, sunny.cloud_cover);
  EXPECT_GT(rain.weather.rain_intensity, 0.0f);
  EXPECT_GT(rain.weather.wetness, 0.5f);
  EXPECT_EQ(sunny.weather.rain_intensity, 0.0f);
  EXPECT_GT(fog.haze_per_metre, 10.0f * sunny.haze_per_metre);
  EXPECT_GT(fog.fog, 0.9f);
  // Fog and overcast skies are grey: haze without the clear sky's blue cast.
  EXPECT_LT(fog.haze_colour.b / fog.haze_colour.r, sunny.haze_colour.b / sunny.haze_colour.r);
}

TEST(Atmosphere, HazeMatchesTheHorizonAhead) {
  AtmosphereState s;
  s.sun_direction = sunAt(5.0, 270.0);  // low in the west
  const AtmosphereLook west = computeAtmosphereLook(s, glm::vec3(-1, 0, -0.3f));
  const AtmosphereLook east = computeAtmosphereLook(s, glm::vec3(1, 0, -0.3f));
  EXPECT_GT(luminance(west.haze_colour), luminance(east.haze_colour));
  EXPECT_NEAR(luminance(west.haze_colour), luminance(clearSkyExposed(west, {-1, 0, 0.035f})), 1e-3f);
}

TEST(Weather, WmoCodesAndNames) {
  EXPECT_EQ(weatherFromWmoCode(0), WeatherState::Sunny);
  EXPECT_EQ(weatherFromWmoCode(2), WeatherState::PartlyCloudy);
  EXPECT_EQ(weatherFromWmoCode(3), WeatherState::Overcast);
  EXPECT_EQ(weatherFromWmoCode(45), WeatherState::Fog);
  EXPECT_EQ(weatherFromWmoCode(53), WeatherState::Rain);
  EXPECT_EQ(weatherFromWmoCode(81), WeatherState::Rain);
  EXPECT_EQ(weatherFromWmoCode(95), WeatherState::Rain);
  EXPECT_EQ(weatherFromWmoCode(73), WeatherState::Snow);
  EXPECT_FALSE(weatherFromWmoCode(42));
  for (const char* name : {"sunny", "cloudy", "overcast", "rain", "fog", "snow"})
    EXPECT_STREQ(weatherName(*parseWeatherState(name)), name);
  EXPECT_EQ(parseWeatherState("partly-cloudy"), WeatherState::PartlyCloudy);
  EXPECT_FALSE(parseWeatherState("live"));
  WeatherReport foggy;
  foggy.wmo_code = 45;
  foggy.visibility_m = 200.0f;
  EXPECT_NEAR(weatherFor(foggy).haze_per_metre, 3.912f / 200.0f, 1e-6f);
}

}  // namespace
}  // namespace polis
