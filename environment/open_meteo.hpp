#pragma once
// `--weather live`: the current weather at a place from Open-Meteo (no key), with a timeout,
// an on-disk cache and a stated fallback:
//   1. a cached answer for the place younger than max_age_s is used without asking;
//   2. else the service is asked (connect and total timeouts);
//   3. if that fails (offline, timeout, HTTP error, malformed JSON) a warning names the URL and
//      what was wrong, and the cached answer of any age is used, else plain `sunny`.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "environment/weather.hpp"

namespace polis {

inline constexpr const char* kOpenMeteoUrl = "https://api.open-meteo.com/v1/forecast";

struct WeatherFetchOptions {
  std::string base_url = kOpenMeteoUrl;  // the query string is appended
  long connect_timeout_ms = 3000;
  long total_timeout_ms = 5000;
  std::filesystem::path cache_dir;  // empty: no cache
  int64_t max_age_s = 30 * 60;
  std::optional<int64_t> now_unix;  // "now" for the cache age; std::nullopt: the system clock
};

enum class WeatherSource { Live, Cache, StaleCache, Fallback };
const char* weatherSourceName(WeatherSource source);  // "live", "cache", "stale cache", "fallback"

struct LiveWeather {
  WeatherReport report;  // fallback: a clear-sky report
  Weather weather;
  WeatherSource source = WeatherSource::Fallback;
  int64_t age_s = 0;  // of the answer used (0 when live or fallback)
  std::vector<std::string> warnings;  // each names the URL or cache file and what was wrong
};

// $POLIS_WEATHER_URL, else kOpenMeteoUrl.
std::string defaultWeatherUrl();
// $POLIS_CACHE_DIR/weather, else $XDG_CACHE_HOME/polis/weather, else ~/.cache/polis/weather.
std::filesystem::path defaultWeatherCacheDir();

// base_url + "?latitude=..&longitude=..&current=weather_code,cloud_cover,precipitation,visibility".
std::string openMeteoUrl(std::string_view base_url, double latitude_deg, double longitude_deg);

// Open-Meteo's JSON: "current.weather_code" is required, cloud_cover (%), precipitation (mm)
// and visibility (m) are read when present. std::nullopt with `error` saying what is wrong.
std::optional<WeatherReport> parseOpenMeteo(std::string_view json, std::string& error);

// Never throws; the steps above.
LiveWeather fetchLiveWeather(double latitude_deg, double longitude_deg,
                             const WeatherFetchOptions& options);

}  // namespace polis
