#include "apps/environment_args.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "environment/atmosphere.hpp"
#include "environment/celestial.hpp"
#include "environment/open_meteo.hpp"

namespace polis {
namespace {

float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

}  // namespace

std::optional<EnvironmentChoice> parseEnvironmentArgs(const EnvironmentArgs& args, std::string& error) {
  EnvironmentChoice choice;
  if (!args.time.empty()) {
    choice.local = parseCivilTime(args.time, error);
    if (!choice.local) return std::nullopt;
    const auto utc = civilToUtc(*choice.local, args.tz, error);
    if (!utc) return std::nullopt;
    choice.utc_s = *utc;
  }
  if (args.weather == "live") {
    choice.live_weather = true;
  } else if (!args.weather.empty()) {
    choice.weather = parseWeatherState(args.weather);
    if (!choice.weather) {
      error = "--weather '" + args.weather + "': expected live, sunny, cloudy, overcast, rain, fog or snow";
      return std::nullopt;
    }
  }
  choice.weather_url = args.weather_url.empty() ? defaultWeatherUrl() : args.weather_url;
  return choice;
}

std::string applyEnvironment(const EnvironmentChoice& choice, const GeoPoint& origin,
                             FrameOptions& options, Diagnostics& diagnostics, int* weekday) {
  if (!choice.any()) return {};
  AtmosphereState state;
  state.sun_direction = options.sun_direction;
  char line[256];
  std::string summary;
  if (choice.local) {
    const SunMoon sky = sunMoonAt(origin.lat_deg, origin.lon_deg, choice.utc_s);
    state.sun_direction = directionEnu(sky.sun);
    state.moon_direction = directionEnu(sky.moon);
    state.moon_illuminated = float(sky.moon_illuminated);
    // Seconds of the day move the clouds and the rain between frames of an animation.
    state.time_s = float(choice.utc_s % 86400);
    options.sun_direction = state.sun_direction;
    options.local_hour = float(choice.local->hourOfDay());
    options.night = smoothstep(6.0f, -6.0f, float(sky.sun.elevation_deg));
    const CivilTime& t = *choice.local;
    const std::chrono::weekday day{std::chrono::sys_days{
        std::chrono::year{t.year} / std::chrono::month{unsigned(t.month)} / std::chrono::day{unsigned(t.day)}}};
    if (weekday) *weekday = int(day.iso_encoding()) - 1;
    std::snprintf(line, sizeof line, "sun az %.1f el %.1f deg, moon az %.1f el %.1f deg (%.0f%% lit)",
                  sky.sun.azimuth_deg, sky.sun.elevation_deg, sky.moon.azimuth_deg,
                  sky.moon.elevation_deg, 100.0 * sky.moon_illuminated);
    summary = line;
  }
  if (choice.live_weather) {
    WeatherFetchOptions fetch;
    fetch.base_url = choice.weather_url;
    fetch.cache_dir = defaultWeatherCacheDir();
    const LiveWeather live = fetchLiveWeather(origin.lat_deg, origin.lon_deg, fetch);
    for (const std::string& w : live.warnings) diagnostics.warn("weather", "--weather live", w);
    state.weather = live.weather;
    std::snprintf(line, sizeof line, "weather %s (WMO %d, %s)", weatherName(live.weather.state),
                  live.report.wmo_code, weatherSourceName(live.source));
  } else {
    state.weather = weatherFor(choice.weather.value_or(WeatherState::Sunny));
    std::snprintf(line, sizeof line, "weather %s", weatherName(state.weather.state));
  }
  summary += (summary.empty() ? "" : ", ") + std::string(line);
  options.atmosphere = state;
  return summary;
}

}  // namespace polis
