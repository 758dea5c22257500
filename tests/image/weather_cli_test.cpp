// `polis render --weather live` end to end against a local HTTP server (127.0.0.1): the weather
// line it prints for a recorded Open-Meteo answer, and for garbage the fallback with a counted
// warning: exit code 0, or 1 under --strict (README: 1 when --strict and any warning).
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "../support/replay_server.hpp"
#include "../support/shell_run.hpp"

namespace {

namespace fs = std::filesystem;
using polis::test::ReplayServer;

using PolisRun = polis::test::ShellRun;

std::string fixture(const std::string& name) {
  std::ifstream in(fs::path(POLIS_TEST_DATA_DIR) / "weather" / name);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class WeatherCli : public ::testing::Test {
 protected:
  // A cache of its own per test, so no earlier answer stands in for the server's.
  void SetUp() override {
    cache_ = fs::path(POLIS_ACTUAL_DIR) /
             ("weather-cache-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(cache_);
  }
  void TearDown() override { fs::remove_all(cache_); }

  PolisRun render(const ReplayServer& server, const std::string& extra) const {
    fs::create_directories(POLIS_ACTUAL_DIR);
    const std::string scene = (fs::path(POLIS_TEST_DATA_DIR) / "scenes" / "block.toml").string();
    const std::string out = (fs::path(POLIS_ACTUAL_DIR) / "weather_cli.png").string();
    const std::string cmd = "POLIS_VALIDATE=1 POLIS_CACHE_DIR=" + cache_.string() + " " + POLIS_BINARY +
                            " render --scene " + scene + " --size 64x48 --validate --weather live --weather-url " +
                            server.url() + " --out " + out + " " + extra;
    return polis::test::runShell(cmd);
  }

  fs::path cache_;
};

TEST_F(WeatherCli, LiveAnswerSetsTheWeather) {
  ReplayServer server(200, fixture("open_meteo_aachen_rain.json"));
  const PolisRun r = render(server, "--strict");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("weather rain (WMO 63, live)"), std::string::npos) << r.output;
  EXPECT_EQ(server.requests(), 1);
  EXPECT_NE(server.lastRequestLine().find("current="), std::string::npos) << server.lastRequestLine();
  // The answer is cached: a second run asks nobody, even with the server answering garbage.
  ReplayServer garbage(200, "<html>not json</html>");
  const PolisRun again = render(garbage, "--strict");
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("weather rain (WMO 63, cache)"), std::string::npos) << again.output;
  EXPECT_EQ(garbage.requests(), 0);
}

TEST_F(WeatherCli, GarbageFallsBackWithACountedWarning) {
  ReplayServer server(200, "{\"current\": [1, 2");
  const PolisRun r = render(server, "");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("weather sunny (WMO 0, fallback)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(server.url()), std::string::npos) << "the warning names the URL: " << r.output;
  const PolisRun strict = render(server, "--strict");
  EXPECT_EQ(strict.exit_code, 1) << strict.output;
  EXPECT_NE(strict.output.find("weather sunny (WMO 0, fallback)"), std::string::npos) << strict.output;
}

TEST_F(WeatherCli, ErrorStatusFallsBack) {
  ReplayServer server(503, "{\"error\": true}");
  const PolisRun r = render(server, "");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("weather sunny (WMO 0, fallback)"), std::string::npos) << r.output;
}

}  // namespace
