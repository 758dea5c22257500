// polis-sumo-snapshot: one simulation from its start to an instant, in a process of its own
// (traffic/traffic_snapshot.hpp), its vehicles written to OUT.
// usage: polis-sumo-snapshot NET ROUTES(comma-separated) OUT BEGIN_S UNTIL_S STEP_S SEED
//        ORIGIN_LAT ORIGIN_LON
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "importers/diagnostics.hpp"
#include "traffic/traffic_snapshot.hpp"

int main(int argc, char** argv) {
  if (argc != 10) {
    std::fprintf(stderr, "usage: polis-sumo-snapshot NET ROUTES OUT BEGIN_S UNTIL_S STEP_S SEED LAT LON\n");
    return 2;
  }
  std::vector<std::filesystem::path> routes;
  std::stringstream list(argv[2]);
  for (std::string r; std::getline(list, r, ',');) routes.emplace_back(r);
  polis::SimulationOptions options;
  options.begin_s = std::atof(argv[4]);
  options.step_s = std::atof(argv[6]);
  options.seed = unsigned(std::atol(argv[7]));
  const polis::GeoPoint origin{std::atof(argv[8]), std::atof(argv[9]), 0};
  polis::Diagnostics diagnostics;
  auto sim = polis::TrafficSimulation::start(argv[1], routes, options, origin, diagnostics);
  if (!sim) {
    for (const auto& d : diagnostics.all()) std::fprintf(stderr, "%s: %s\n", d.where.c_str(), d.message.c_str());
    return 1;
  }
  sim->advanceTo(std::atof(argv[5]));
  if (std::string error = polis::writeSnapshot(argv[3], {sim->vehicles(), sim->signalApproaches()}); !error.empty()) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  return 0;
}
