// The rendered signals show SUMO's lights: a crossing of two two-way roads with a signal node
// on each approach (OSM's way of mapping them, before the stop line). netconvert joins them
// into one traffic light; every signal's head follows the lane it faces, opposite approaches
// alike, crossing ones not green together, each head red and green in turn.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <unistd.h>

#include "city/street_furniture.hpp"
#include "importers/osm_import.hpp"
#include "scene/traffic_view.hpp"
#include "traffic/demand.hpp"
#include "traffic/sumo_network.hpp"
#include "traffic/sumo_tools.hpp"

namespace polis {
namespace {

namespace fs = std::filesystem;
constexpr GeoPoint kOrigin{50.0, 6.0, 0};

// Node 1 the crossing; arms 2 (west), 3 (east), 4 (south), 5 (north), 300 m out; signals
// 12..15 on each arm 20 m before the crossing.
fs::path writeCrossing(const fs::path& dir) {
  const double m_lat = 1.0 / 111200.0, m_lon = 1.0 / (111200.0 * std::cos(50.0 * M_PI / 180.0));
  struct Node {
    long id;
    double east, north;
    bool signal;
  };
  const Node nodes[] = {{1, 0, 0, false},     {2, -300, 0, false}, {3, 300, 0, false},  {4, 0, -300, false},
                        {5, 0, 300, false},    {12, -20, 0, true},  {13, 20, 0, true},   {14, 0, -20, true},
                        {15, 0, 20, true}};
  const fs::path file = dir / "crossing.osm";
  std::ofstream out(file);
  out << "<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6' generator='polis tests'>\n";
  for (const Node& n : nodes) {
    out << "<node id='" << n.id << "' version='1' lat='" << kOrigin.lat_deg + n.north * m_lat << "' lon='"
        << kOrigin.lon_deg + n.east * m_lon << "'>";
    if (n.signal) out << "<tag k='highway' v='traffic_signals'/>";
    out << "</node>\n";
  }
  // Each arm a way from the crossing outwards; the signal serves traffic coming in (backward).
  const long arms[4][2] = {{12, 2}, {13, 3}, {14, 4}, {15, 5}};
  for (int a = 0; a < 4; ++a) {
    out << "<way id='" << 100 + a << "' version='1'><nd ref='1'/><nd ref='" << arms[a][0] << "'/><nd ref='"
        << arms[a][1] << "'/><tag k='highway' v='secondary'/></way>\n";
  }
  out << "</osm>\n";
  return file;
}

TEST(SignalHeads, FollowTheTrafficLightOfTheLaneTheyFace) {
  if (!sumoHome()) GTEST_SKIP() << "SUMO not installed";
  const fs::path dir = fs::temp_directory_path() / ("polis-signals-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path osm = writeCrossing(dir);
  Diagnostics diagnostics;
  OsmImportOptions import_options;
  import_options.origin = kOrigin;
  LoadedCity city;
  city.import = importOsm(osm, import_options, diagnostics);
  ASSERT_EQ(city.import.furniture.size(), 4u);
  city.furniture = placeFurniture(city.import.furniture, city.import.streets, city.import.street_nodes,
                                  defaultFurnitureStyles(), {});
  const auto network = buildSumoNetwork(osm, dir / "cache", diagnostics, &city.import.streets);
  ASSERT_TRUE(network) << (diagnostics.count() ? diagnostics.all()[0].message : "");
  DemandOptions demand;
  demand.end_s = 300;
  demand.period_s = 3;
  const auto trips = randomTrips(*network, demand, diagnostics);
  ASSERT_TRUE(trips);
  auto sim = TrafficSimulation::start(network->net_file, {*trips}, {}, kOrigin, diagnostics);
  ASSERT_TRUE(sim);
  std::map<std::size_t, std::set<SignalState>> seen;
  std::size_t samples = 0;
  for (double t = 2; t <= 240; t += 2) {
    sim->advanceTo(t);
    const std::vector<SignalHead> heads = signalHeads(city, sim->signalApproaches());
    ASSERT_EQ(heads.size(), 4u) << "at " << t << " s";
    std::map<std::size_t, SignalState> state;
    for (const SignalHead& h : heads) {
      state[h.furniture] = h.state;
      seen[h.furniture].insert(h.state);
    }
    // Furniture in file order: signals 12 (west), 13 (east), 14 (south), 15 (north).
    EXPECT_EQ(state[0], state[1]) << "west and east at " << t << " s";
    EXPECT_EQ(state[2], state[3]) << "south and north at " << t << " s";
    EXPECT_FALSE(state[0] == SignalState::Green && state[2] == SignalState::Green) << "both green at " << t << " s";
    ++samples;
  }
  ASSERT_EQ(seen.size(), 4u);
  for (const auto& [furniture, states] : seen) {
    EXPECT_TRUE(states.count(SignalState::Red)) << "signal " << furniture << " never red";
    EXPECT_TRUE(states.count(SignalState::Green)) << "signal " << furniture << " never green";
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace polis
