// Live counts from a local HTTP server (127.0.0.1, started by the test): a good answer is used
// and cached; a server that hangs, answers garbage or an error status gives one warning naming
// the URL, bounded in time, and the last good answer is used instead; none cached: no counts.
#include "traffic/live_counts.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "../../support/replay_server.hpp"

namespace polis {
namespace {

namespace fs = std::filesystem;
using test::ReplayServer;

constexpr const char* kAnswer =
    "{\"counts\": [{\"way\": 1001, \"direction\": \"forward\", \"hour\": 8, \"count\": 240},"
    " {\"way\": 2000, \"direction\": \"both\", \"hour\": 8, \"count\": 300}]}";

class LiveCounts : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("polis-live-counts-" + std::to_string(getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  LiveCountsOptions options() const {
    LiveCountsOptions o;
    o.cache_dir = dir_;
    o.http.connect_timeout_ms = 500;
    o.http.total_timeout_ms = 800;
    return o;
  }
  fs::path dir_;
};

TEST_F(LiveCounts, AGoodAnswerIsUsedAndCached) {
  ReplayServer good(200, kAnswer);
  Diagnostics diagnostics;
  const auto counts = fetchLiveCounts(good.url(), options(), diagnostics);
  ASSERT_TRUE(counts);
  ASSERT_EQ(counts->size(), 2u);
  EXPECT_EQ((*counts)[1].direction, CountDirection::Both);
  EXPECT_EQ(diagnostics.count(), 0u);
  EXPECT_EQ(good.requests(), 1);
  EXPECT_TRUE(fs::exists(liveCountsCacheFile(dir_, good.url())));
}

TEST_F(LiveCounts, ABadOrHangingSourceFallsBackToTheLastGoodAnswer) {
  struct Failure {
    int status;
    const char* body;
    bool hang;
  };
  for (const Failure& f : {Failure{200, "{\"counts\": [", false}, Failure{503, "busy", false},
                           Failure{200, "", true}, Failure{200, "{\"counts\": []}", false}}) {
    ReplayServer bad(f.status, f.body, f.hang);
    // Nothing cached yet: no counts, one warning.
    {
      Diagnostics diagnostics;
      EXPECT_FALSE(fetchLiveCounts(bad.url(), options(), diagnostics));
      ASSERT_EQ(diagnostics.count("traffic-live"), 1u);
      EXPECT_EQ(diagnostics.all()[0].where, bad.url());
    }
    // The source's last good answer cached: it is used, with a warning saying so.
    fs::create_directories(dir_);
    std::ofstream(liveCountsCacheFile(dir_, bad.url())) << kAnswer;
    Diagnostics diagnostics;
    const auto started = std::chrono::steady_clock::now();
    const auto counts = fetchLiveCounts(bad.url(), options(), diagnostics);
    EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(3)) << "bounded in time";
    ASSERT_TRUE(counts) << f.status << " " << f.body;
    EXPECT_EQ(counts->size(), 2u);
    ASSERT_EQ(diagnostics.count("traffic-live"), 1u);
    EXPECT_NE(diagnostics.all()[0].message.find("last good answer"), std::string::npos);
    std::printf("%s: %s\n", diagnostics.all()[0].where.c_str(), diagnostics.all()[0].message.c_str());
    fs::remove_all(dir_);
  }
}

}  // namespace
}  // namespace polis
