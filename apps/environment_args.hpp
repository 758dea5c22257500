#pragma once
// `polis render --time T --tz Z --weather W [--weather-url U]`: the sun and moon where they
// stand at the scene origin at that local time, and the weather, as FrameOptions::atmosphere.
#include <optional>
#include <string>

#include "engine/renderer.hpp"
#include "environment/civil_time.hpp"
#include "environment/weather.hpp"
#include "importers/diagnostics.hpp"
#include "importers/local_frame.hpp"

namespace polis {

struct EnvironmentArgs {
  std::string time;         // local "YYYY-MM-DDTHH:MM[:SS]"; empty: the fixed daylight sun
  std::string tz = "UTC";   // IANA name or offset (environment/civil_time.hpp)
  std::string weather;      // empty (fixed look unless --time), live, sunny, cloudy, overcast, rain, fog, snow
  std::string weather_url;  // empty: $POLIS_WEATHER_URL, else Open-Meteo
};

// The arguments checked before anything is loaded.
struct EnvironmentChoice {
  std::optional<CivilTime> local;  // with utc_s
  int64_t utc_s = 0;
  bool live_weather = false;
  std::optional<WeatherState> weather;  // fixed state; none and not live: sunny
  std::string weather_url;
  bool any() const { return local || live_weather || weather; }
};

// std::nullopt with `error` (for exit code 2) for a bad time, zone or weather name.
std::optional<EnvironmentChoice> parseEnvironmentArgs(const EnvironmentArgs& args, std::string& error);

// Sets options.atmosphere (when choice.any()), and with a time also sun_direction (the real
// sun), local_hour, *weekday (0 Monday) and night (1 below -6 deg of sun elevation, 0 above
// +6, smooth between); --night and --hour give way to --time.
// Live weather's warnings (offline, timeout, bad answer) go to `diagnostics` as "weather".
// Returns a one-line summary for the log.
std::string applyEnvironment(const EnvironmentChoice& choice, const GeoPoint& origin,
                             FrameOptions& options, Diagnostics& diagnostics, int* weekday);

}  // namespace polis
