#include "traffic/demand.hpp"

#include <cstdio>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "support/atomic_file.hpp"
#include "traffic/net_projection.hpp"
#include "traffic/sumo_tools.hpp"

namespace polis {
namespace fs = std::filesystem;
namespace {

// Share of the day's traffic in each hour, per cent (sums to 100).
constexpr double kHourlySharePct[24] = {0.8, 0.5, 0.4, 0.4, 0.6, 1.5, 4.0, 7.0, 7.2, 5.8, 5.3, 5.5,
                                        5.8, 5.8, 5.9, 6.6, 7.6, 7.8, 6.6, 4.9, 3.5, 2.7, 2.2, 1.6};
constexpr double kQuarterHourS = 900;

std::string densities(const DemandOptions& options, double& end_s) {
  if (!options.daily_profile) return std::to_string(options.insertion_density);
  // randomTrips.py splits [begin, end] evenly among the values: quarter hours, the last one
  // complete (departures after the wanted end are harmless).
  const int quarters = std::max(1, int(std::ceil((options.end_s - options.begin_s) / kQuarterHourS - 1e-9)));
  end_s = options.begin_s + quarters * kQuarterHourS;
  std::string list;
  for (int q = 0; q < quarters; ++q) {
    char value[32];
    const double mid = options.begin_s + (q + 0.5) * kQuarterHourS;
    std::snprintf(value, sizeof value, "%.3f", options.insertion_density * dailyTrafficFactor(mid));
    list += (q ? " " : "") + std::string(value);
  }
  return list;
}

}  // namespace

double dailyTrafficFactor(double time_s) {
  const double day = std::fmod(std::fmod(time_s, 86400.0) + 86400.0, 86400.0) / 3600.0;
  const double x = day - 0.5;  // hours from the first hour's middle
  const int h0 = int(std::floor(x));
  const double f = x - h0;
  const double a = kHourlySharePct[(h0 + 24) % 24], b = kHourlySharePct[(h0 + 25) % 24];
  return (a + f * (b - a)) / (100.0 / 24.0);
}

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
  double end_s = options.end_s;
  const std::string density = options.insertion_density > 0 ? densities(options, end_s) : "";
  char key[256];
  std::snprintf(key, sizeof key, "%s.%s-%s%s-%g-%g-%g-%g%s-%.0f-%u.xml", network.hash.c_str(),
                options.routed ? "routes" : "trips", options.vehicle_class.c_str(), options.prefix.c_str(),
                options.begin_s, end_s, options.period_s, options.insertion_density,
                options.daily_profile ? "d" : "", min_distance_m, options.seed);
  const fs::path trips = network.net_file.parent_path() / key;
  if (fs::exists(trips)) return trips;
  // Routed: the trips are a step on the way (randomTrips.py runs duarouter on them).
  const fs::path temporary = temporaryPathFor(trips);
  const fs::path trips_on_the_way = temporaryPathFor(trips.string() + ".trips");
  std::vector<std::string> argv{
      sumoPython(), (*home / "tools" / "randomTrips.py").string(), "-n", network.net_file.string(),
      "-o", options.routed ? trips_on_the_way.string() : temporary.string(), "--seed", std::to_string(options.seed),
      "-b", std::to_string(options.begin_s), "-e", std::to_string(end_s),
      "--fringe-factor", "5", "--min-distance", std::to_string(min_distance_m),
      "--vehicle-class", options.vehicle_class, "--vclass", options.vehicle_class, "--remove-loops",
      "--trip-attributes", "departLane=\"best\" departSpeed=\"max\" departPos=\"random\""};
  if (!options.prefix.empty()) argv.insert(argv.end(), {"--prefix", options.prefix});
  if (options.routed) argv.insert(argv.end(), {"-r", temporary.string()});
  if (options.insertion_density > 0) {
    argv.push_back("--insertion-density");
    for (std::size_t at = 0; at < density.size();) {  // one argument per value
      const std::size_t space = std::min(density.find(' ', at), density.size());
      argv.push_back(density.substr(at, space - at));
      at = space + 1;
    }
  } else {
    argv.insert(argv.end(), {"--period", std::to_string(options.period_s)});
  }
  const ToolRun run = runTool(argv, network.net_file.parent_path() / (std::string(key) + ".log"));
  discardFile(trips_on_the_way);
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
