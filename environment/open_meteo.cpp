#include "environment/open_meteo.hpp"
#include "support/atomic_file.hpp"
#include "support/http_get.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>

namespace polis {
namespace {

constexpr size_t kMaxResponseBytes = 1 << 20;  // Open-Meteo's current weather is ~1 KiB

int64_t nowUnix(const WeatherFetchOptions& options) {
  if (options.now_unix) return *options.now_unix;
  using namespace std::chrono;
  return duration_cast<seconds>(system_clock::now().time_since_epoch()).count();
}

// One file per place, rounded to 0.01 deg (~1 km): weather does not change within that.
std::filesystem::path cacheFile(const std::filesystem::path& dir, double lat, double lon) {
  char name[64];
  std::snprintf(name, sizeof name, "open-meteo_%.2f_%.2f.json", lat, lon);
  return dir / name;
}

struct CachedAnswer {
  WeatherReport report;
  int64_t fetched_unix = 0;
};

std::optional<CachedAnswer> readCache(const std::filesystem::path& file, std::vector<std::string>& warnings) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  try {
    const auto j = nlohmann::json::parse(text.str());
    std::string error;
    auto report = parseOpenMeteo(j.at("response").get<std::string>(), error);
    if (!report) throw std::runtime_error(error);
    return CachedAnswer{*report, j.at("fetched_unix").get<int64_t>()};
  } catch (const std::exception& e) {
    warnings.push_back(file.string() + ": unreadable weather cache ignored (" + e.what() + ")");
    return std::nullopt;
  }
}

void writeCache(const std::filesystem::path& file, const std::string& response, int64_t now,
                std::vector<std::string>& warnings) {
  const std::string error = writeFileAtomically(
      file, nlohmann::json{{"fetched_unix", now}, {"response", response}}.dump() + "\n");
  if (!error.empty()) warnings.push_back("weather cache not written: " + error);
}

std::optional<float> optionalNumber(const nlohmann::json& current, const char* key) {
  auto it = current.find(key);
  if (it == current.end() || !it->is_number()) return std::nullopt;
  return it->get<float>();
}

}  // namespace

const char* weatherSourceName(WeatherSource source) {
  switch (source) {
    case WeatherSource::Live: return "live";
    case WeatherSource::Cache: return "cache";
    case WeatherSource::StaleCache: return "stale cache";
    case WeatherSource::Fallback: return "fallback";
  }
  return "fallback";
}

std::string defaultWeatherUrl() {
  if (const char* url = std::getenv("POLIS_WEATHER_URL"); url && *url) return url;
  return kOpenMeteoUrl;
}

std::filesystem::path defaultWeatherCacheDir() {
  if (const char* d = std::getenv("POLIS_CACHE_DIR"); d && *d) return std::filesystem::path(d) / "weather";
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
    return std::filesystem::path(x) / "polis" / "weather";
  if (const char* h = std::getenv("HOME"); h && *h)
    return std::filesystem::path(h) / ".cache" / "polis" / "weather";
  return {};
}

std::string openMeteoUrl(std::string_view base_url, double latitude_deg, double longitude_deg) {
  char query[160];
  std::snprintf(query, sizeof query,
                "latitude=%.4f&longitude=%.4f&current=weather_code,cloud_cover,precipitation,visibility,snow_depth",
                latitude_deg, longitude_deg);
  std::string url(base_url);
  url += url.find('?') == std::string::npos ? '?' : '&';
  return url + query;
}

std::optional<WeatherReport> parseOpenMeteo(std::string_view json, std::string& error) {
  const auto j = nlohmann::json::parse(json, nullptr, false);
  if (j.is_discarded()) {
    error = "response is not JSON";
    return std::nullopt;
  }
  if (!j.is_object() || !j.contains("current") || !j["current"].is_object()) {
    error = j.is_object() && j.contains("reason") && j["reason"].is_string()
                ? "service error: " + j["reason"].get<std::string>()
                : "no \"current\" object in the response";
    return std::nullopt;
  }
  const auto& current = j["current"];
  const auto code = current.find("weather_code");
  if (code == current.end() || !code->is_number_integer()) {
    error = "\"current.weather_code\" missing or not an integer";
    return std::nullopt;
  }
  WeatherReport report;
  report.wmo_code = code->get<int>();
  if (!weatherFromWmoCode(report.wmo_code)) {
    error = "\"current.weather_code\" " + std::to_string(report.wmo_code) + " is not a WMO code";
    return std::nullopt;
  }
  if (auto cover = optionalNumber(current, "cloud_cover")) report.cloud_cover = *cover / 100.0f;
  report.precipitation_mm = optionalNumber(current, "precipitation");
  report.visibility_m = optionalNumber(current, "visibility");
  report.snow_depth_m = optionalNumber(current, "snow_depth");
  return report;
}

LiveWeather fetchLiveWeather(double latitude_deg, double longitude_deg,
                             const WeatherFetchOptions& options) {
  LiveWeather live;
  const int64_t now = nowUnix(options);
  std::optional<CachedAnswer> cached;
  std::filesystem::path file;
  if (!options.cache_dir.empty()) {
    file = cacheFile(options.cache_dir, latitude_deg, longitude_deg);
    cached = readCache(file, live.warnings);
  }
  auto use = [&](const WeatherReport& report, WeatherSource source, int64_t age_s) {
    live.report = report;
    live.weather = weatherFor(report);
    live.source = source;
    live.age_s = age_s;
    return live;
  };
  if (cached && now - cached->fetched_unix >= 0 && now - cached->fetched_unix < options.max_age_s)
    return use(cached->report, WeatherSource::Cache, now - cached->fetched_unix);

  const std::string url = openMeteoUrl(options.base_url, latitude_deg, longitude_deg);
  HttpResult http = httpGet(url, {options.connect_timeout_ms, options.total_timeout_ms, kMaxResponseBytes});
  std::string error = http.error;
  if (http.ok) {
    if (auto report = parseOpenMeteo(http.body, error)) {
      if (!file.empty()) writeCache(file, http.body, now, live.warnings);
      return use(*report, WeatherSource::Live, 0);
    }
  }
  if (cached) {
    live.warnings.push_back(url + ": " + error + "; using the cached weather from " +
                            std::to_string((now - cached->fetched_unix) / 60) + " min ago");
    return use(cached->report, WeatherSource::StaleCache, now - cached->fetched_unix);
  }
  live.warnings.push_back(url + ": " + error + "; no cached weather, using sunny");
  return use(WeatherReport{}, WeatherSource::Fallback, 0);
}

}  // namespace polis
