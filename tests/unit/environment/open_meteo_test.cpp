// `--weather live` against a local HTTP server on 127.0.0.1 that replays a recorded Open-Meteo
// answer, a malformed one, an error status, or never answers; and the cache around it.
#include "environment/open_meteo.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "../../support/replay_server.hpp"
#include "../../support/time_limits.hpp"

namespace polis {
namespace {

using test::ReplayServer;

std::string readFixture(const std::string& name) {
  std::ifstream in(std::string(POLIS_TEST_DATA_DIR) + "/weather/" + name);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class OpenMeteoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    cache_ = std::filesystem::temp_directory_path() /
             ("polis-weather-test-" + std::to_string(getpid()) + "-" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(cache_);
  }
  void TearDown() override { std::filesystem::remove_all(cache_); }

  WeatherFetchOptions options(const ReplayServer& server, int64_t now = 1718994600) const {
    WeatherFetchOptions o;
    o.base_url = server.url();
    o.connect_timeout_ms = 500;
    o.total_timeout_ms = 300;
    o.cache_dir = cache_;
    o.now_unix = now;
    return o;
  }

  std::filesystem::path cache_;
};

TEST(OpenMeteo, ParsesRecordedResponse) {
  std::string error;
  auto report = parseOpenMeteo(readFixture("open_meteo_aachen_rain.json"), error);
  ASSERT_TRUE(report) << error;
  EXPECT_EQ(report->wmo_code, 63);
  EXPECT_FLOAT_EQ(*report->cloud_cover, 1.0f);
  EXPECT_FLOAT_EQ(*report->precipitation_mm, 0.8f);
  EXPECT_FLOAT_EQ(*report->visibility_m, 7300.0f);
  const Weather w = weatherFor(*report);
  EXPECT_EQ(w.state, WeatherState::Rain);
  EXPECT_GT(w.rain_intensity, 0.4f);
  EXPECT_GT(w.wetness, 0.8f);
}

// A clear morning after a night of snow: the sky is sunny, the ground still white.
TEST(OpenMeteo, LyingSnowWhitensTheGroundWhateverTheWeatherNow) {
  std::string error;
  auto report = parseOpenMeteo(readFixture("open_meteo_aachen_snow_lying.json"), error);
  ASSERT_TRUE(report) << error;
  ASSERT_TRUE(report->snow_depth_m);
  EXPECT_FLOAT_EQ(*report->snow_depth_m, 0.08f);
  const Weather w = weatherFor(*report);
  EXPECT_EQ(w.state, WeatherState::Sunny);
  EXPECT_FLOAT_EQ(w.snow_cover, 1.0f);
  EXPECT_FLOAT_EQ(w.snow_intensity, 0.0f);  // nothing falling
  auto rain = parseOpenMeteo(readFixture("open_meteo_aachen_rain.json"), error);
  ASSERT_TRUE(rain);
  EXPECT_FALSE(rain->snow_depth_m);
  EXPECT_FLOAT_EQ(weatherFor(*rain).snow_cover, 0.0f);
  EXPECT_GT(weatherFor(WeatherState::Snow).snow_cover, 0.5f);
}

TEST(OpenMeteo, RejectsBadResponsesWithReason) {
  std::string error;
  EXPECT_FALSE(parseOpenMeteo("{\"current\": {\"weather_code\": 6", error));
  EXPECT_EQ(error, "response is not JSON");
  EXPECT_FALSE(parseOpenMeteo("{\"error\":true,\"reason\":\"Latitude must be in range\"}", error));
  EXPECT_NE(error.find("Latitude must be in range"), std::string::npos);
  EXPECT_FALSE(parseOpenMeteo("{\"current\":{\"weather_code\":\"rain\"}}", error));
  EXPECT_NE(error.find("weather_code"), std::string::npos);
  EXPECT_FALSE(parseOpenMeteo("{\"current\":{\"weather_code\":42}}", error));
  EXPECT_NE(error.find("not a WMO code"), std::string::npos);
  EXPECT_FALSE(parseOpenMeteo("[1,2,3]", error));
}

TEST(OpenMeteo, UrlCarriesPlaceAndFields) {
  EXPECT_EQ(openMeteoUrl("http://x/v1/forecast", 50.7753, 6.0839),
            "http://x/v1/forecast?latitude=50.7753&longitude=6.0839&current=weather_code,cloud_cover,"
            "precipitation,visibility,snow_depth");
  EXPECT_NE(openMeteoUrl("http://x/f?key=1", 0, 0).find("?key=1&latitude="), std::string::npos);
}

TEST_F(OpenMeteoTest, LiveAnswerIsUsedAndCached) {
  ReplayServer server(200, readFixture("open_meteo_aachen_rain.json"));
  const LiveWeather live = fetchLiveWeather(50.7753, 6.0839, options(server));
  EXPECT_EQ(live.source, WeatherSource::Live);
  EXPECT_EQ(live.weather.state, WeatherState::Rain);
  EXPECT_TRUE(live.warnings.empty()) << live.warnings.front();
  EXPECT_NE(server.lastRequestLine().find("GET /v1/forecast?latitude=50.7753&longitude=6.0839"), std::string::npos)
      << server.lastRequestLine();
  // Ten minutes later the cache answers without asking.
  const LiveWeather again = fetchLiveWeather(50.7753, 6.0839, options(server, 1718994600 + 600));
  EXPECT_EQ(again.source, WeatherSource::Cache);
  EXPECT_EQ(again.age_s, 600);
  EXPECT_EQ(again.weather.state, WeatherState::Rain);
  EXPECT_EQ(server.requests(), 1);
  // After the max age it asks again.
  const LiveWeather later = fetchLiveWeather(50.7753, 6.0839, options(server, 1718994600 + 3600));
  EXPECT_EQ(later.source, WeatherSource::Live);
  EXPECT_EQ(server.requests(), 2);
}

TEST_F(OpenMeteoTest, MalformedResponseFallsBackToSunnyWithWarning) {
  ReplayServer server(200, "{\"current\": {\"weather_code\": 6");
  const LiveWeather live = fetchLiveWeather(50.7753, 6.0839, options(server));
  EXPECT_EQ(live.source, WeatherSource::Fallback);
  EXPECT_EQ(live.weather.state, WeatherState::Sunny);
  ASSERT_EQ(live.warnings.size(), 1u);
  EXPECT_NE(live.warnings[0].find(server.url()), std::string::npos) << live.warnings[0];
  EXPECT_NE(live.warnings[0].find("not JSON"), std::string::npos) << live.warnings[0];
  EXPECT_NE(live.warnings[0].find("sunny"), std::string::npos) << live.warnings[0];
}

TEST_F(OpenMeteoTest, ErrorStatusFallsBackToStaleCache) {
  {
    ReplayServer good(200, readFixture("open_meteo_aachen_rain.json"));
    ASSERT_EQ(fetchLiveWeather(50.7753, 6.0839, options(good)).source, WeatherSource::Live);
  }
  ReplayServer server(503, "{\"error\":true}");
  const LiveWeather live = fetchLiveWeather(50.7753, 6.0839, options(server, 1718994600 + 7200));
  EXPECT_EQ(live.source, WeatherSource::StaleCache);
  EXPECT_EQ(live.weather.state, WeatherState::Rain);
  EXPECT_EQ(live.age_s, 7200);
  ASSERT_EQ(live.warnings.size(), 1u);
  EXPECT_NE(live.warnings[0].find("HTTP status 503"), std::string::npos) << live.warnings[0];
  EXPECT_NE(live.warnings[0].find("120 min ago"), std::string::npos) << live.warnings[0];
}

TEST_F(OpenMeteoTest, ServerThatNeverAnswersTimesOut) {
  ReplayServer server(200, "", /*hang=*/true);
  const auto start = std::chrono::steady_clock::now();
  const LiveWeather live = fetchLiveWeather(50.7753, 6.0839, options(server));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 2.0 * test::kTimeScale);
  EXPECT_EQ(live.source, WeatherSource::Fallback);
  ASSERT_EQ(live.warnings.size(), 1u);
  EXPECT_NE(live.warnings[0].find("timed out"), std::string::npos) << live.warnings[0];
}

TEST_F(OpenMeteoTest, OversizedAnswerIsCutOffAtTheCap) {
  // 4 MiB of a plausible answer: the client stops reading at 1 MiB.
  std::string body = "{\"current\": {\"weather_code\": 61, \"padding\": \"";
  body.append(4u << 20, 'x');
  body += "\"}}";
  ReplayServer server(200, body);
  const LiveWeather live = fetchLiveWeather(50.7753, 6.0839, options(server));
  EXPECT_EQ(live.source, WeatherSource::Fallback);
  ASSERT_EQ(live.warnings.size(), 1u);
  EXPECT_NE(live.warnings[0].find("larger than 1024 KiB"), std::string::npos) << live.warnings[0];
  EXPECT_FALSE(std::filesystem::exists(cache_) && !std::filesystem::is_empty(cache_));
}

TEST_F(OpenMeteoTest, AnswerTricklingInTimesOut) {
  // A byte every 50 ms: it would take minutes; the total time cap ends it.
  ReplayServer server(200, readFixture("open_meteo_aachen_rain.json"), false, 50);
  const auto start = std::chrono::steady_clock::now();
  const LiveWeather live = fetchLiveWeather(50.7753, 6.0839, options(server));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 2.0 * test::kTimeScale);
  EXPECT_EQ(live.source, WeatherSource::Fallback);
  ASSERT_EQ(live.warnings.size(), 1u);
  EXPECT_NE(live.warnings[0].find("timed out"), std::string::npos) << live.warnings[0];
}

TEST_F(OpenMeteoTest, OnlyWebAddressesAreFetched) {
  WeatherFetchOptions o;
  o.base_url = "file:///etc/passwd";
  o.cache_dir = cache_;
  o.now_unix = 1718994600;
  const LiveWeather live = fetchLiveWeather(50.7753, 6.0839, o);
  EXPECT_EQ(live.source, WeatherSource::Fallback);
  ASSERT_EQ(live.warnings.size(), 1u);
  EXPECT_NE(live.warnings[0].find("file:///etc/passwd"), std::string::npos) << live.warnings[0];
}

TEST_F(OpenMeteoTest, NothingListeningFallsBack) {
  WeatherFetchOptions o;
  o.base_url = "http://127.0.0.1:1/v1/forecast";  // port 1: refused
  o.cache_dir = cache_;
  o.connect_timeout_ms = 300;
  o.total_timeout_ms = 300;
  const LiveWeather live = fetchLiveWeather(50.7753, 6.0839, o);
  EXPECT_EQ(live.source, WeatherSource::Fallback);
  EXPECT_EQ(live.warnings.size(), 1u);
}

TEST_F(OpenMeteoTest, CorruptCacheIsReportedAndIgnored) {
  ReplayServer server(200, readFixture("open_meteo_aachen_clear.json"));
  std::filesystem::create_directories(cache_);
  std::ofstream(cache_ / "open-meteo_50.78_6.08.json") << "garbage";
  const LiveWeather live = fetchLiveWeather(50.7753, 6.0839, options(server));
  EXPECT_EQ(live.source, WeatherSource::Live);
  EXPECT_EQ(live.weather.state, WeatherState::Sunny);
  ASSERT_EQ(live.warnings.size(), 1u);
  EXPECT_NE(live.warnings[0].find("unreadable weather cache"), std::string::npos);
}

}  // namespace
}  // namespace polis
