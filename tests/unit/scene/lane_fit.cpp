// SUMO's vehicles on the lanes the city renders: a hand-written grid with the layouts that
// netconvert lays out differently from our streets by itself (a 2+1 lane road, a 4-lane
// road, one-way streets with sidewalks and with a contraflow bicycle edge, a tagged width).
// With the lanes laid out from our street records, vehicles lie on our lane centrelines
// (median <= 0.3 m, 99th percentile <= 1 m); netconvert's own layout does not.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "importers/osm_import.hpp"
#include "scene/lane_fit.hpp"
#include "traffic/demand.hpp"
#include "traffic/sumo_network.hpp"
#include "traffic/sumo_tools.hpp"
#include "traffic/traffic_simulation.hpp"

namespace polis {
namespace {

namespace fs = std::filesystem;

constexpr GeoPoint kOrigin{50.0, 6.0, 0};
constexpr int kGrid = 3;
constexpr double kSpacingDeg = 0.0025;  // ~280 m north-south, ~180 m east-west

long nodeId(int i, int j) { return 1 + i + j * kGrid; }

// East-west ways 100 + j, north-south ways 200 + i, each through the grid's nodes.
fs::path writeGrid(const fs::path& dir) {
  const char* east_west[kGrid] = {
      "<tag k='highway' v='secondary'/><tag k='lanes' v='3'/><tag k='lanes:forward' v='2'/>",
      "<tag k='highway' v='residential'/><tag k='sidewalk' v='both'/>",
      "<tag k='highway' v='primary'/><tag k='lanes' v='4'/>"};
  const char* north_south[kGrid] = {
      "<tag k='highway' v='residential'/><tag k='oneway' v='yes'/><tag k='sidewalk' v='both'/>",
      "<tag k='highway' v='tertiary'/><tag k='oneway' v='yes'/><tag k='oneway:bicycle' v='no'/>",
      "<tag k='highway' v='tertiary'/><tag k='width' v='8'/>"};
  const fs::path file = dir / "lanes.osm";
  std::ofstream out(file);
  out << "<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6' generator='polis tests'>\n";
  for (int j = 0; j < kGrid; ++j)
    for (int i = 0; i < kGrid; ++i)
      out << "<node id='" << nodeId(i, j) << "' version='1' lat='" << kOrigin.lat_deg + j * kSpacingDeg
          << "' lon='" << kOrigin.lon_deg + i * kSpacingDeg << "'/>\n";
  for (int j = 0; j < kGrid; ++j) {
    out << "<way id='" << 100 + j << "' version='1'>";
    for (int i = 0; i < kGrid; ++i) out << "<nd ref='" << nodeId(i, j) << "'/>";
    out << east_west[j] << "</way>\n";
  }
  for (int i = 0; i < kGrid; ++i) {
    out << "<way id='" << 200 + i << "' version='1'>";
    // The middle one-way street runs north to south.
    for (int k = 0; k < kGrid; ++k) out << "<nd ref='" << nodeId(i, i == 1 ? kGrid - 1 - k : k) << "'/>";
    out << north_south[i] << "</way>\n";
  }
  out << "</osm>\n";
  return file;
}

class LaneFitTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("polis-lane-fit-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    osm_ = writeGrid(dir_);
    Diagnostics diagnostics;
    OsmImportOptions options;
    options.origin = kOrigin;
    streets_ = new OsmImportResult(importOsm(osm_, options, diagnostics));
  }
  static void TearDownTestSuite() {
    delete streets_;
    fs::remove_all(dir_);
  }
  void SetUp() override {
    if (!sumoHome()) GTEST_SKIP() << "SUMO not installed";
  }

  // Ten minutes of traffic read every 5 s, measured against our lanes.
  static std::optional<LaneFit> simulate(const SumoNetwork& network, NetEdges& net) {
    Diagnostics diagnostics;
    std::string error;
    auto edges = readNetEdges(network.net_file, error);
    EXPECT_TRUE(edges) << error;
    if (!edges) return std::nullopt;
    net = std::move(*edges);
    DemandOptions demand;
    demand.end_s = 600;
    demand.period_s = 1;
    demand.seed = 5;
    const auto trips = randomTrips(network, demand, diagnostics);
    EXPECT_TRUE(trips);
    if (!trips) return std::nullopt;
    auto sim = TrafficSimulation::start(network.net_file, {*trips}, {}, kOrigin, diagnostics);
    EXPECT_TRUE(sim);
    if (!sim) return std::nullopt;
    LaneFit fit(*streets_, net);
    for (double t = 5; t <= 600; t += 5) {
      sim->advanceTo(t);
      for (const VehicleState& v : sim->vehicles()) fit.add(v);
    }
    return fit;
  }

  static fs::path dir_, osm_;
  static OsmImportResult* streets_;
};
fs::path LaneFitTest::dir_, LaneFitTest::osm_;
OsmImportResult* LaneFitTest::streets_ = nullptr;

TEST_F(LaneFitTest, VehiclesLieOnTheRenderedLanes) {
  ASSERT_EQ(streets_->streets.size(), 6u);
  Diagnostics diagnostics;
  const auto network = buildSumoNetwork(osm_, dir_ / "cache", diagnostics, &streets_->streets);
  ASSERT_TRUE(network) << (diagnostics.count() ? diagnostics.all()[0].message : "");
  NetEdges net;
  auto fit = simulate(*network, net);
  ASSERT_TRUE(fit);
  const LaneFitReport r = fit->report();
  std::printf("%zu positions on our lanes: median %.2f m, 99th percentile %.2f m (%zu in junctions)\n",
              r.measured, r.median_m, r.p99_m, r.in_junction);
  for (const OffLaneEdge& e : r.worst) std::printf("  %s: %zu off, %s\n", e.edge.c_str(), e.positions, e.why.c_str());
  ASSERT_GT(r.measured, 500u);
  EXPECT_LE(r.median_m, 0.3);
  EXPECT_LE(r.p99_m, 1.0);
  EXPECT_EQ(r.unknown_way, 0u);
  const NetworkAgreement a = fit->agreement();
  EXPECT_GE(a.edges, 10u);
  EXPECT_EQ(a.lane_count_differs, 0u);
}

TEST_F(LaneFitTest, NetconvertsOwnLayoutIsOffTheRenderedLanes) {
  Diagnostics diagnostics;
  const auto network = buildSumoNetwork(osm_, dir_ / "cache", diagnostics);  // no street records
  ASSERT_TRUE(network);
  NetEdges net;
  auto fit = simulate(*network, net);
  ASSERT_TRUE(fit);
  const LaneFitReport r = fit->report();
  ASSERT_GT(r.measured, 500u);
  EXPECT_GT(r.p99_m, 1.0) << "the 2+1 road and the contraflow one-way street lie off our lanes";
  EXPECT_FALSE(r.worst.empty());
}

TEST_F(LaneFitTest, UnknownEdgesAndJunctionsAreNotMeasured) {
  NetEdges net;
  NetEdge edge;
  edge.id = "999";
  edge.osm_ways = {999};
  edge.lanes.resize(1);
  net.edges.emplace(edge.id, edge);
  LaneFit fit(*streets_, net);
  VehicleState v;
  v.edge = ":junction_0";
  EXPECT_FALSE(fit.add(v));
  v.edge = "not-in-the-network";
  EXPECT_FALSE(fit.add(v));
  v.edge = "999";
  EXPECT_FALSE(fit.add(v));
  const LaneFitReport r = fit.report();
  EXPECT_EQ(r.measured, 0u);
  EXPECT_EQ(r.in_junction, 2u);
  EXPECT_EQ(r.unknown_way, 1u);
}

}  // namespace
}  // namespace polis
