// Demand calibrated to real traffic counts (../shared/data/traffic): the counts files are read
// (and a broken one is reported), GEH is the traffic engineers' formula, and on Berlin-Adlershof
// the calibrated simulation reproduces the manual car counts on every counted edge.
#include "traffic/calibration.hpp"
#include "traffic/way_counts.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "traffic/sumo_tools.hpp"

namespace polis {
namespace {

namespace fs = std::filesystem;

std::optional<fs::path> dataFile(const std::string& name) {
  std::vector<fs::path> roots;
  if (const char* data = std::getenv("POLIS_DATA")) roots.emplace_back(data);
  roots.emplace_back(fs::path(POLIS_SOURCE_DIR) / "data");
  roots.emplace_back(fs::path(POLIS_SOURCE_DIR) / ".." / "shared" / "data");
  for (const fs::path& root : roots)
    if (fs::exists(root / name)) return root / name;
  return std::nullopt;
}

TEST(Calibration, GehIsTheTrafficEngineersFormula) {
  EXPECT_DOUBLE_EQ(geh(100, 100), 0);
  EXPECT_NEAR(geh(150, 100), std::sqrt(20.0), 1e-12);  // sqrt(2 * 50^2 / 250)
  EXPECT_NEAR(geh(0, 50), 10.0, 1e-12);
  EXPECT_DOUBLE_EQ(geh(0, 0), 0);
}

TEST(Calibration, ReadsTheCountsOfBothScenariosAndReportsBrokenFiles) {
  const auto adlershof = dataFile("traffic/doerpfeldstr/edge_data_cars.xml");
  const auto wildau = dataFile("traffic/wildau/edgedata-file_Wildau.xml");
  if (!adlershof || !wildau) GTEST_SKIP() << "../shared/data/traffic not found";
  Diagnostics diagnostics;
  const auto a = readEdgeCounts(*adlershof, diagnostics);
  ASSERT_TRUE(a);
  ASSERT_EQ(a->edges.size(), 4u);
  EXPECT_EQ(a->edges[0].edge, "178028204#9");
  EXPECT_EQ(a->edges[0].count, 274);
  EXPECT_EQ(a->begin_s, 50300);
  EXPECT_EQ(a->end_s, 54100);
  const auto w = readEdgeCounts(*wildau, diagnostics);
  ASSERT_TRUE(w);
  EXPECT_EQ(w->edges.size(), 18u);
  EXPECT_EQ(diagnostics.count(), 0u);

  const fs::path broken = fs::temp_directory_path() / "polis_broken_counts.xml";
  std::ofstream(broken) << "<meandata><interval begin='0' end='3600'><edge id='a' entered='x'/>"
                           "<edge entered='3'/><edge id='b' entered='12'/></interval>";
  Diagnostics bad;
  const auto partial = readEdgeCounts(broken, bad);
  EXPECT_FALSE(partial) << "unclosed XML";
  ASSERT_EQ(bad.count("traffic-counts"), 1u);
  EXPECT_NE(bad.all()[0].message.find("line 1"), std::string::npos) << bad.all()[0].message;
  std::ofstream(broken) << "<meandata><interval begin='0' end='3600'><edge id='a' entered='x'/>"
                           "<edge entered='3'/><edge id='b' entered='12'/></interval></meandata>";
  Diagnostics skipped;
  const auto good_part = readEdgeCounts(broken, skipped);
  ASSERT_TRUE(good_part);
  EXPECT_EQ(good_part->edges.size(), 1u);  // the two bad edges skipped, each with a warning
  EXPECT_EQ(skipped.count("traffic-counts"), 2u);
  fs::remove(broken);
}

TEST(Calibration, AdlershofCarCountsAreReproduced) {
  const auto net = dataFile("traffic/doerpfeldstr/net.net.xml.gz");
  const auto counts_file = dataFile("traffic/doerpfeldstr/edge_data_cars.xml");
  if (!net || !counts_file) GTEST_SKIP() << "../shared/data/traffic not found";
  if (!sumoHome()) GTEST_SKIP() << "SUMO not installed";
  Diagnostics diagnostics;
  const auto counts = readEdgeCounts(*counts_file, diagnostics);
  ASSERT_TRUE(counts);
  const fs::path work = fs::temp_directory_path() / ("polis_calibration_" + std::to_string(getpid()));
  const auto result = calibrateToCounts(*net, *counts, {}, work, diagnostics);
  ASSERT_TRUE(result) << (diagnostics.count() ? diagnostics.all()[0].message : "");
  EXPECT_GT(result->vehicles, 500u);
  for (const EdgeComparison& e : result->edges) {
    std::printf("%-16s counted %5.0f simulated %5.0f GEH %.2f\n", e.edge.c_str(), e.counted, e.simulated, e.geh);
    EXPECT_LT(e.geh, 5.0) << e.edge;
  }
  EXPECT_EQ(result->calibrated_share, 1.0);
  fs::remove_all(work);
}

// Wildau: calibrated on two thirds of its 18 counted edges, compared on all. The held-out edges
// show how far random demand is from the counts it was not fitted to (not asserted: that is what
// live or fuller counts are for).
TEST(Calibration, WildauCalibratedEdgesAreReproducedAndHeldOutOnesReported) {
  const auto net = dataFile("traffic/wildau/net.net.xml.gz");
  const auto counts_file = dataFile("traffic/wildau/edgedata-file_Wildau.xml");
  if (!net || !counts_file) GTEST_SKIP() << "../shared/data/traffic not found";
  if (!sumoHome()) GTEST_SKIP() << "SUMO not installed";
  Diagnostics diagnostics;
  const auto counts = readEdgeCounts(*counts_file, diagnostics);
  ASSERT_TRUE(counts);
  CalibrationOptions options;
  options.hold_out_every = 3;
  options.begin_s = 53990;  // the counting period (the file's interval starts the day)
  options.end_s = 61000;
  const fs::path work = fs::temp_directory_path() / ("polis_calibration_wildau_" + std::to_string(getpid()));
  const auto result = calibrateToCounts(*net, *counts, options, work, diagnostics);
  ASSERT_TRUE(result) << (diagnostics.count() ? diagnostics.all()[0].message : "");
  std::size_t held_out = 0;
  for (const EdgeComparison& e : result->edges) {
    if (e.calibrated) {
      EXPECT_LT(e.geh, 5.0) << e.edge;
    }
    held_out += !e.calibrated;
  }
  EXPECT_EQ(held_out, 6u);
  EXPECT_EQ(result->calibrated_share, 1.0);
  std::printf("Wildau: GEH < 5 on %.0f%% of 12 calibrated edges, %.0f%% of 6 held out\n",
              100 * result->calibrated_share, 100 * result->held_out_share);
  fs::remove_all(work);
}

TEST(WayCounts, CsvRowsThatCannotBeReadAreSkippedByLine) {
  Diagnostics diagnostics;
  const auto counts = parseWayCountsCsv(
      "way,direction,hour,count\n"
      "123,forward,8,640\n"
      "124,sideways,8,10\n"
      "125,both,25,10\n"
      "126,both,7\n"
      "-5,both,7,3\n"
      "127,backward,7,1e9\n"
      "\n"
      "128,both,7,12.5\r\n",
      "c.csv", diagnostics);
  ASSERT_TRUE(counts);
  ASSERT_EQ(counts->size(), 2u);
  EXPECT_EQ((*counts)[0].way, 123);
  EXPECT_EQ((*counts)[0].direction, CountDirection::Forward);
  EXPECT_EQ((*counts)[1].count, 12.5);
  EXPECT_EQ((*counts)[1].where, "c.csv:9");
  ASSERT_EQ(diagnostics.count("traffic-counts"), 5u);
  EXPECT_EQ(diagnostics.all()[0].where, "c.csv:3");
  EXPECT_EQ(diagnostics.all()[1].where, "c.csv:4");
  EXPECT_NE(diagnostics.all()[1].message.find("hour"), std::string::npos);
}

TEST(WayCounts, UnusableFilesAreMessagesNotCrashes) {
  for (const char* text : {"", "\n\n", "way,hour,count\n1,8,3\n", "way,direction,hour,count\n",
                           "way,direction,hour,count\nx,y,z,w\n", "\xff\xfe\x00garbage"}) {
    Diagnostics diagnostics;
    EXPECT_FALSE(parseWayCountsCsv(text, "bad.csv", diagnostics)) << text;
    EXPECT_GE(diagnostics.count("traffic-counts"), 1u);
  }
  for (const char* text : {"", "{", "[]", "{\"counts\": 3}", "{\"counts\": [{\"way\": 33e442200000}]}", "{\"counts\": [{\"way\": \"x\"}]}",
                           "{\"counts\": [{\"way\": 1, \"direction\": \"both\", \"hour\": 99, \"count\": 1}]}"}) {
    Diagnostics diagnostics;
    EXPECT_FALSE(parseWayCountsJson(text, "http://127.0.0.1/counts", diagnostics)) << text;
    EXPECT_GE(diagnostics.count("traffic-counts"), 1u);
  }
  Diagnostics diagnostics;
  const auto counts = parseWayCountsJson(
      "{\"counts\": [{\"way\": 7, \"direction\": \"backward\", \"hour\": 17, \"count\": 420}, 5]}", "live",
      diagnostics);
  ASSERT_TRUE(counts);
  ASSERT_EQ(counts->size(), 1u);
  EXPECT_EQ((*counts)[0].direction, CountDirection::Backward);
  EXPECT_EQ((*counts)[0].hour, 17);
  EXPECT_EQ(diagnostics.count("traffic-counts"), 1u);
  EXPECT_EQ(diagnostics.all()[0].where, "live counts[1]");
}

}  // namespace
}  // namespace polis
