#include "environment/open_meteo.hpp"
#include "support/atomic_file.hpp"

#include <curl/curl.h>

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

struct HttpResult {
  bool ok = false;
  std::string body;
  std::string error;
  bool oversized = false;  // the answer passed kMaxResponseBytes: cut off there
};

size_t appendBody(char* data, size_t size, size_t count, void* user) {
  auto* result = static_cast<HttpResult*>(user);
  if (result->body.size() + size * count > kMaxResponseBytes) {
    result->oversized = true;
    return 0;  // aborts the transfer
  }
  result->body.append(data, size * count);
  return size * count;
}

HttpResult httpGet(const std::string& url, const WeatherFetchOptions& options) {
  static std::once_flag init;
  std::call_once(init, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
  HttpResult result;
  CURL* curl = curl_easy_init();
  if (!curl) {
    result.error = "libcurl could not start";
    return result;
  }
  char message[CURL_ERROR_SIZE]{};
  curl_easy_setopt(curl, CURLOPT_URL, url.c_str());
  curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, appendBody);
  curl_easy_setopt(curl, CURLOPT_WRITEDATA, &result);
  curl_easy_setopt(curl, CURLOPT_ERRORBUFFER, message);
  curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS, options.connect_timeout_ms);
  curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS, options.total_timeout_ms);
  // Timeouts by signal would break worker threads; libcurl then needs the threaded resolver.
  curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);
  curl_easy_setopt(curl, CURLOPT_FOLLOWLOCATION, 1L);
  curl_easy_setopt(curl, CURLOPT_MAXREDIRS, 3L);
  // Web addresses only, also after a redirect (no file:, no other protocol a URL could name),
  // and the server's certificate checked: libcurl's defaults, stated so no change drops them.
  curl_easy_setopt(curl, CURLOPT_PROTOCOLS_STR, "http,https");
  curl_easy_setopt(curl, CURLOPT_REDIR_PROTOCOLS_STR, "http,https");
  curl_easy_setopt(curl, CURLOPT_SSL_VERIFYPEER, 1L);
  curl_easy_setopt(curl, CURLOPT_SSL_VERIFYHOST, 2L);
  curl_easy_setopt(curl, CURLOPT_MAXFILESIZE_LARGE, static_cast<curl_off_t>(kMaxResponseBytes));
  curl_easy_setopt(curl, CURLOPT_USERAGENT, "polis/0.1 (city renderer)");
  const CURLcode code = curl_easy_perform(curl);
  long status = 0;
  curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &status);
  curl_easy_cleanup(curl);
  if (result.oversized || code == CURLE_FILESIZE_EXCEEDED) {
    result.error = "answer larger than " + std::to_string(kMaxResponseBytes >> 10) + " KiB, cut off";
    return result;
  }
  if (code != CURLE_OK) {
    result.error = *message ? message : curl_easy_strerror(code);
    if (code == CURLE_OPERATION_TIMEDOUT) result.error = "timed out: " + result.error;
    return result;
  }
  if (status < 200 || status >= 300) {
    result.error = "HTTP status " + std::to_string(status);
    return result;
  }
  result.ok = true;
  return result;
}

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
  HttpResult http = httpGet(url, options);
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
