#include "traffic/demand.hpp"

#include <cstdio>

#include <algorithm>

#include <glm/geometric.hpp>

#include "support/atomic_file.hpp"
#include "traffic/net_projection.hpp"
#include "traffic/sumo_tools.hpp"

namespace polis {
namespace fs = std::filesystem;

std::optional<fs::path> randomTrips(const SumoNetwork& network, const DemandOptions& options,
                                    Diagnostics& diagnostics) {
  const std::optional<fs::path> home = sumoHome();
  if (!home) {
    diagnostics.warn("traffic-demand", network.net_file.string(), "sumo-tools not installed: no traffic");
    return std::nullopt;
  }
  // Trips a few hundred metres long, shorter on a network smaller than that.
  std::string error;
  double min_distance_m = 300;
  if (const auto location = readNetLocation(network.net_file, error))
    min_distance_m = std::min(300.0, 0.4 * glm::length(location->boundary_max - location->boundary_min));
  char key[192];
  std::snprintf(key, sizeof key, "%s.trips-%g-%g-%g-%g-%.0f-%u.xml", network.hash.c_str(), options.begin_s,
                options.end_s, options.period_s, options.insertion_density, min_distance_m, options.seed);
  const fs::path trips = network.net_file.parent_path() / key;
  if (fs::exists(trips)) return trips;
  const fs::path temporary = temporaryPathFor(trips);
  std::vector<std::string> argv{
      sumoPython(), (*home / "tools" / "randomTrips.py").string(), "-n", network.net_file.string(),
      "-o", temporary.string(), "--seed", std::to_string(options.seed),
      "-b", std::to_string(options.begin_s), "-e", std::to_string(options.end_s),
      "--fringe-factor", "5", "--min-distance", std::to_string(min_distance_m),
      "--vehicle-class", "passenger", "--vclass", "passenger", "--remove-loops",
      "--trip-attributes", "departLane=\"best\" departSpeed=\"max\" departPos=\"random\""};
  if (options.insertion_density > 0) {
    argv.insert(argv.end(), {"--insertion-density", std::to_string(options.insertion_density)});
  } else {
    argv.insert(argv.end(), {"--period", std::to_string(options.period_s)});
  }
  const ToolRun run = runTool(argv, network.net_file.parent_path() / (std::string(key) + ".log"));
  if (run.exit_code != 0 || !fs::exists(temporary)) {
    discardFile(temporary);
    diagnostics.warn("traffic-demand", network.net_file.string(),
                     "randomTrips.py failed (exit " + std::to_string(run.exit_code) + "): " + logTail(run.log));
    return std::nullopt;
  }
  if (std::string error = commitFile(temporary, trips); !error.empty()) {
    diagnostics.warn("traffic-demand", trips.string(), error);
    return std::nullopt;
  }
  return trips;
}

}  // namespace polis
