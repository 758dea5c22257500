// SUMO on a hand-written street grid: the network is built and cached, vehicles drive where the
// OSM ways are (in the scene's frame), respect a one-way street and a speed limit, the same
// seed gives the same traffic, and an unusable extract is a message, not a crash.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include <glm/geometric.hpp>

#include "importers/local_frame.hpp"
#include "traffic/calibration.hpp"
#include "traffic/demand.hpp"
#include "traffic/net_edges.hpp"
#include "traffic/way_counts.hpp"
#include "traffic/sumo_network.hpp"
#include "traffic/stepping_bench.hpp"
#include "traffic/sumo_tools.hpp"
#include "traffic/traffic_simulation.hpp"
#include "traffic/traffic_snapshot.hpp"

namespace polis {
namespace {

namespace fs = std::filesystem;

constexpr GeoPoint kOrigin{50.0, 6.0, 0};
constexpr int kGrid = 4;             // nodes per side
constexpr double kSpacingDeg = 0.0018;  // ~200 m north-south, ~130 m east-west
constexpr long kOneWay = 2001;       // the second north-south street: one way, northbound, 30 km/h

long nodeId(int i, int j) { return 1 + i + j * kGrid; }
GeoPoint nodeAt(int i, int j) { return {kOrigin.lat_deg + j * kSpacingDeg, kOrigin.lon_deg + i * kSpacingDeg, 0}; }

// East-west ways 1000 + j, north-south ways 2000 + i (south to north).
fs::path writeGrid(const fs::path& dir) {
  const fs::path file = dir / "grid.osm";
  std::ofstream out(file);
  out << "<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6' generator='polis tests'>\n";
  for (int j = 0; j < kGrid; ++j)
    for (int i = 0; i < kGrid; ++i) {
      const GeoPoint p = nodeAt(i, j);
      out << "<node id='" << nodeId(i, j) << "' version='1' lat='" << p.lat_deg << "' lon='" << p.lon_deg << "'/>\n";
    }
  for (int j = 0; j < kGrid; ++j) {
    out << "<way id='" << 1000 + j << "' version='1'>";
    for (int i = 0; i < kGrid; ++i) out << "<nd ref='" << nodeId(i, j) << "'/>";
    out << "<tag k='highway' v='secondary'/><tag k='maxspeed' v='50'/></way>\n";
  }
  for (int i = 0; i < kGrid; ++i) {
    out << "<way id='" << 2000 + i << "' version='1'>";
    for (int j = 0; j < kGrid; ++j) out << "<nd ref='" << nodeId(i, j) << "'/>";
    out << "<tag k='highway' v='residential'/>";
    if (2000 + i == kOneWay) out << "<tag k='oneway' v='yes'/><tag k='maxspeed' v='30'/>";
    out << "</way>\n";
  }
  out << "</osm>\n";
  return file;
}

// Distance from p to the polyline of way `way` in local metres.
double distanceToWay(const LocalFrame& frame, long way, glm::dvec2 p) {
  std::vector<glm::dvec2> points;
  for (int k = 0; k < kGrid; ++k) {
    const GeoPoint g = way >= 2000 ? nodeAt(int(way - 2000), k) : nodeAt(k, int(way - 1000));
    points.push_back(frame.toLocal2d(g.lat_deg, g.lon_deg));
  }
  double best = 1e9;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const glm::dvec2 a = points[k], b = points[k + 1];
    const double t = std::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
    best = std::min(best, glm::length(p - (a + t * (b - a))));
  }
  return best;
}

long wayOfEdge(const std::string& edge) {
  const std::string digits = edge.substr(edge[0] == '-' ? 1 : 0);
  return std::atol(digits.c_str());
}

class SumoTraffic : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("polis-sumo-test-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    osm_ = writeGrid(dir_);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  void SetUp() override {
    if (!sumoHome()) GTEST_SKIP() << "SUMO not installed";
  }

  // The grid's traffic from 0 to `until_s`, sampled every 10 s.
  static std::vector<std::vector<VehicleState>> simulate(double until_s, unsigned seed) {
    Diagnostics diagnostics;
    const auto network = buildSumoNetwork(osm_, dir_ / "cache", diagnostics);
    EXPECT_TRUE(network) << (diagnostics.count() ? diagnostics.all()[0].message : "");
    if (!network) return {};
    DemandOptions demand;
    demand.end_s = until_s;
    demand.period_s = 2;
    demand.seed = seed;
    const auto trips = randomTrips(*network, demand, diagnostics);
    EXPECT_TRUE(trips) << (diagnostics.count() ? diagnostics.all()[0].message : "");
    if (!trips) return {};
    SimulationOptions options;
    options.seed = seed;
    auto sim = TrafficSimulation::start(network->net_file, {*trips}, options, kOrigin, diagnostics);
    EXPECT_TRUE(sim) << (diagnostics.count() ? diagnostics.all()[0].message : "");
    if (!sim) return {};
    std::vector<std::vector<VehicleState>> samples;
    for (double t = 10; t <= until_s; t += 10) {
      sim->advanceTo(t);
      samples.push_back(sim->vehicles());
    }
    return samples;
  }

  static fs::path dir_, osm_;
};
fs::path SumoTraffic::dir_, SumoTraffic::osm_;

TEST_F(SumoTraffic, NetworkIsBuiltOnceAndCached) {
  Diagnostics diagnostics;
  const auto first = buildSumoNetwork(osm_, dir_ / "cache_once", diagnostics);
  ASSERT_TRUE(first) << (diagnostics.count() ? diagnostics.all()[0].message : "");
  const auto second = buildSumoNetwork(osm_, dir_ / "cache_once", diagnostics);
  ASSERT_TRUE(second);
  EXPECT_FALSE(first->from_cache);
  EXPECT_TRUE(second->from_cache);
  EXPECT_EQ(first->net_file, second->net_file);
  std::string error;
  const auto location = readNetLocation(first->net_file, error);
  ASSERT_TRUE(location) << error;
  EXPECT_EQ(location->utm_zone, 32);  // 6 degrees east
  EXPECT_TRUE(location->north);
  // The one-way street has no edge against it; two-way streets have both.
  std::ifstream in(first->net_file);
  const std::string net((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(net.find("id=\"-" + std::to_string(kOneWay) + "#"), std::string::npos);
  EXPECT_NE(net.find("id=\"-" + std::to_string(2000) + "#"), std::string::npos);
  EXPECT_EQ(diagnostics.count(), 0u);
}

TEST_F(SumoTraffic, VehiclesDriveOnTheWaysObeyingOneWayAndSpeedLimit) {
  const auto samples = simulate(600, 7);
  ASSERT_FALSE(samples.empty());
  const LocalFrame frame(kOrigin);
  std::size_t seen = 0, on_one_way = 0;
  std::vector<double> offsets;
  for (const auto& sample : samples)
    for (const VehicleState& v : sample) {
      if (v.edge.empty() || v.edge[0] == ':') continue;  // inside a junction
      ++seen;
      const long way = wayOfEdge(v.edge);
      offsets.push_back(distanceToWay(frame, way, v.centre));
      if (way == kOneWay) {
        ++on_one_way;
        EXPECT_NE(v.edge[0], '-') << v.id << " against the one-way street";
        // Northbound: heading within 20 degrees of north.
        const double off_north = std::min(v.heading_deg, 360.0 - v.heading_deg);
        EXPECT_LT(off_north, 20.0) << v.id << " heading " << v.heading_deg;
        EXPECT_LE(v.speed_mps, 30 / 3.6 * 1.4) << v.id;  // speed factors spread about 1
      }
    }
  ASSERT_GT(seen, 100u);
  EXPECT_GT(on_one_way, 0u);
  std::sort(offsets.begin(), offsets.end());
  const double median = offsets[offsets.size() / 2], p99 = offsets[offsets.size() * 99 / 100];
  std::printf("%zu vehicle samples: centre to the OSM way median %.2f m, 99th percentile %.2f m\n", seen,
              median, p99);
  // Lanes lie beside the way's centreline: half a lane (two-way) or on it (one-way).
  EXPECT_LT(median, 2.5);
  EXPECT_LT(p99, 4.0);
}

TEST_F(SumoTraffic, SameSeedSameTraffic) {
  const auto a = simulate(300, 11), b = simulate(300, 11);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  std::size_t compared = 0;
  for (std::size_t s = 0; s < a.size(); ++s) {
    ASSERT_EQ(a[s].size(), b[s].size()) << "sample " << s;
    for (std::size_t k = 0; k < a[s].size(); ++k) {
      EXPECT_EQ(a[s][k].id, b[s][k].id);
      EXPECT_EQ(a[s][k].centre, b[s][k].centre);
      ++compared;
    }
  }
  EXPECT_GT(compared, 50u);
}

TEST_F(SumoTraffic, LibsumoAndLibtraciStepTheSameTraffic) {
  Diagnostics diagnostics;
  const auto network = buildSumoNetwork(osm_, dir_ / "cache", diagnostics);
  ASSERT_TRUE(network);
  DemandOptions demand;
  demand.end_s = 400;
  demand.period_s = 2;
  const auto trips = randomTrips(*network, demand, diagnostics);
  ASSERT_TRUE(trips);
  SteppingInput input{network->net_file, *trips, 0, 100, 20};
  std::string error;
  const auto sumo = measureLibsumo(input, error);
  ASSERT_TRUE(sumo) << error;
  const auto traci = measureLibtraci(input, error);
  ASSERT_TRUE(traci) << error;
  EXPECT_GT(sumo->vehicles_mean, 3.0);
  EXPECT_EQ(sumo->vehicles_mean, traci->vehicles_mean);
  std::printf("grid: libsumo step %.3f ms readback %.3f ms; libtraci step %.3f ms readback %.3f ms\n",
              sumo->step_ms_median, sumo->readback_ms_median, traci->step_ms_median, traci->readback_ms_median);
}

TEST_F(SumoTraffic, CountsByOsmWayCalibrateTheGridsDemand) {
  Diagnostics diagnostics;
  const auto network = buildSumoNetwork(osm_, dir_ / "cache", diagnostics);
  ASSERT_TRUE(network);
  std::string error;
  const auto net = readNetEdges(network->net_file, error);
  ASSERT_TRUE(net) << error;
  const std::string csv =
      "# the grid's morning peak\n"
      "way,direction,hour,count\n"
      "1001,forward,8,240\n"
      "1001,backward,8,200\n"
      "2000,both,8,300\n"
      "2001,forward,8,180\n"
      "2001,backward,8,50\n"     // against the one-way street: no such road
      "9999,forward,8,100\n"     // not in the extract
      "1002,forward,9,400\n";    // another hour
  const auto by_way = parseWayCountsCsv(csv, "grid.csv", diagnostics);
  ASSERT_TRUE(by_way);
  ASSERT_EQ(by_way->size(), 7u);
  const auto counts = edgeCountsForHour(*by_way, 8, *net, diagnostics);
  ASSERT_TRUE(counts);
  EXPECT_EQ(counts->begin_s, 8 * 3600.0);
  EXPECT_EQ(counts->end_s, 9 * 3600.0);
  ASSERT_EQ(counts->edges.size(), 5u);  // 1001 both ways, 2000 split in two, 2001
  EXPECT_EQ(diagnostics.count("traffic-counts"), 2u);
  for (const Diagnostic& d : diagnostics.all()) std::printf("%s: %s\n", d.where.c_str(), d.message.c_str());
  double split = 0;
  for (const EdgeCount& e : counts->edges)
    if (wayOfEdge(e.edge) == 2000) {
      split += e.count;
      EXPECT_DOUBLE_EQ(e.count, 150);
    }
  EXPECT_DOUBLE_EQ(split, 300);
  CalibrationOptions options;
  options.seed = 3;
  const auto result = calibrateToCounts(network->net_file, *counts, options, dir_ / "calibration", diagnostics);
  ASSERT_TRUE(result) << diagnostics.all().back().message;
  for (const EdgeComparison& e : result->edges)
    std::printf("%s counted %.0f simulated %.0f GEH %.2f\n", e.edge.c_str(), e.counted, e.simulated, e.geh);
  EXPECT_DOUBLE_EQ(result->calibrated_share, 1.0);
}

TEST_F(SumoTraffic, ASnapshotInItsOwnProcessIsTheSimulationsOwn) {
  Diagnostics diagnostics;
  const auto network = buildSumoNetwork(osm_, dir_ / "cache", diagnostics);
  ASSERT_TRUE(network);
  DemandOptions demand;
  demand.end_s = 300;
  demand.period_s = 2;
  demand.seed = 11;
  const auto trips = randomTrips(*network, demand, diagnostics);
  ASSERT_TRUE(trips);
  SimulationOptions options;
  options.step_s = 1.0;
  options.seed = 11;
  const auto child = simulateSnapshot(network->net_file, {*trips}, options, 200, kOrigin, dir_ / "snapshot.txt",
                                      diagnostics);
  ASSERT_TRUE(child) << (diagnostics.count() ? diagnostics.all()[0].message : "");
  auto sim = TrafficSimulation::start(network->net_file, {*trips}, options, kOrigin, diagnostics);
  ASSERT_TRUE(sim);
  sim->advanceTo(200);
  const auto here = sim->vehicles();
  ASSERT_GT(here.size(), 5u);
  ASSERT_EQ(child->vehicles.size(), here.size());
  for (std::size_t i = 0; i < here.size(); ++i) {
    EXPECT_EQ(child->vehicles[i].id, here[i].id);
    EXPECT_NEAR(child->vehicles[i].centre.x, here[i].centre.x, 1e-3);
    EXPECT_NEAR(child->vehicles[i].heading_deg, here[i].heading_deg, 1e-3);
    EXPECT_EQ(child->vehicles[i].lane, here[i].lane);
  }
  EXPECT_EQ(child->signals.size(), sim->signalApproaches().size());
  // A network SUMO cannot load: the child fails, the caller gets a message, not an abort.
  const fs::path broken = dir_ / "broken.net.xml";
  std::ofstream(broken) << "<net><location netOffset=\"0,0\" convBoundary=\"0,0,1,1\" origBoundary=\"6,50,6.1,50.1\" "
                           "projParameter=\"+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs\"/><edge";
  Diagnostics failure;
  EXPECT_FALSE(simulateSnapshot(broken, {*trips}, options, 100, kOrigin, dir_ / "snapshot2.txt", failure));
  ASSERT_EQ(failure.count("traffic-simulation"), 1u);
  std::printf("%s: %s\n", failure.all()[0].where.c_str(), failure.all()[0].message.c_str());
}

TEST_F(SumoTraffic, UnusableExtractIsReported) {
  const fs::path garbage = dir_ / "garbage.osm";
  std::ofstream(garbage) << "<osm version='0.6'><node id='1' lat='x'";
  Diagnostics diagnostics;
  EXPECT_FALSE(buildSumoNetwork(garbage, dir_ / "cache_bad", diagnostics));
  ASSERT_EQ(diagnostics.count("traffic-network"), 1u);
  const Diagnostic d = diagnostics.all()[0];
  EXPECT_NE(d.where.find("garbage.osm"), std::string::npos);
  EXPECT_FALSE(d.message.empty());
  std::printf("%s: %s\n", d.where.c_str(), d.message.c_str());
}

}  // namespace
}  // namespace polis

namespace polis {
namespace {

TEST(DailyTraffic, RushHoursAboveTheMeanNightsFarBelow) {
  double sum = 0;
  for (int minute = 0; minute < 24 * 60; ++minute) sum += dailyTrafficFactor(minute * 60.0);
  EXPECT_NEAR(sum / (24 * 60), 1.0, 0.01);
  EXPECT_GT(dailyTrafficFactor(8 * 3600.0), 1.5);
  EXPECT_GT(dailyTrafficFactor(17 * 3600.0), 1.6);
  EXPECT_LT(dailyTrafficFactor(3 * 3600.0), 0.15);
  EXPECT_GT(dailyTrafficFactor(8 * 3600.0), dailyTrafficFactor(11 * 3600.0));
  // Any day: the next midnight is this one.
  EXPECT_DOUBLE_EQ(dailyTrafficFactor(86400.0 + 5000), dailyTrafficFactor(5000));
}

}  // namespace
}  // namespace polis
