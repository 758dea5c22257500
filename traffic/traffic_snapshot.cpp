#include "traffic/traffic_snapshot.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "support/atomic_file.hpp"
#include "traffic/sumo_tools.hpp"

namespace polis {
namespace fs = std::filesystem;

std::string writeSnapshot(const fs::path& file, const TrafficSnapshot& snapshot) {
  std::string text;
  char line[512];
  for (const SignalApproach& a : snapshot.signals) {
    std::snprintf(line, sizeof line, "S %s %.4f %.4f %.6f %.6f %d\n", a.lane.c_str(), a.stop_line.x, a.stop_line.y,
                  a.direction.x, a.direction.y, int(a.state));
    text += line;
  }
  for (const VehicleState& v : snapshot.vehicles) {
    // Ids and SUMO's edge and lane ids hold no spaces (netconvert's and randomTrips' ids).
    std::snprintf(line, sizeof line, "%s %d %.4f %.4f %.4f %.3f %.3f %.3f %.4f %.4f %s %s %d\n", v.id.c_str(),
                  int(v.kind), v.centre.x, v.centre.y, v.heading_deg, v.length_m, v.width_m, v.height_m,
                  v.speed_mps, v.acceleration_mps2, v.edge.empty() ? "-" : v.edge.c_str(),
                  v.lane.empty() ? "-" : v.lane.c_str(), v.lane_index);
    text += line;
  }
  return writeFileAtomically(file, text);
}

std::optional<TrafficSnapshot> readSnapshot(const fs::path& file, std::string& error) {
  std::ifstream in(file);
  if (!in) {
    error = file.string() + ": no vehicles written";
    return std::nullopt;
  }
  TrafficSnapshot snapshot;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream fields(line);
    if (line.rfind("S ", 0) == 0) {
      SignalApproach a;
      std::string tag;
      int state = 0;
      if (!(fields >> tag >> a.lane >> a.stop_line.x >> a.stop_line.y >> a.direction.x >> a.direction.y >> state) ||
          state < 0 || state > int(SignalState::Off)) {
        error = file.string() + ":" + std::to_string(number) + ": not a signal state";
        return std::nullopt;
      }
      a.state = SignalState(state);
      snapshot.signals.push_back(std::move(a));
      continue;
    }
    VehicleState v;
    int kind = 0;
    if (!(fields >> v.id >> kind >> v.centre.x >> v.centre.y >> v.heading_deg >> v.length_m >> v.width_m >>
          v.height_m >> v.speed_mps >> v.acceleration_mps2 >> v.edge >> v.lane >> v.lane_index) ||
        kind < 0 || kind > int(VehicleKind::Bicycle)) {
      error = file.string() + ":" + std::to_string(number) + ": not a vehicle state";
      return std::nullopt;
    }
    v.kind = VehicleKind(kind);
    if (v.edge == "-") v.edge.clear();
    if (v.lane == "-") v.lane.clear();
    snapshot.vehicles.push_back(std::move(v));
  }
  return snapshot;
}

std::optional<TrafficSnapshot> simulateSnapshot(const fs::path& net_file,
                                                          const std::vector<fs::path>& route_files,
                                                          const SimulationOptions& options, double until_s,
                                                          GeoPoint origin, const fs::path& work_file,
                                                          Diagnostics& diagnostics) {
  std::string routes;
  for (const fs::path& r : route_files) routes += (routes.empty() ? "" : ",") + r.string();
  char numbers[256];
  std::snprintf(numbers, sizeof numbers, "%.3f %.3f %.3f %u %.9f %.9f", options.begin_s, until_s, options.step_s,
                options.seed, origin.lat_deg, origin.lon_deg);
  std::vector<std::string> argv{POLIS_SUMO_SNAPSHOT, net_file.string(), routes, work_file.string()};
  std::istringstream split(numbers);
  for (std::string n; split >> n;) argv.push_back(n);
  discardFile(work_file);
  const ToolRun run = runTool(argv, work_file.string() + ".log");
  if (run.exit_code != 0) {
    diagnostics.warn("traffic-simulation", net_file.string(),
                     "SUMO failed (exit " + std::to_string(run.exit_code) + "): " + logTail(run.log, 3) +
                         "; no traffic");
    return std::nullopt;
  }
  std::string error;
  auto snapshot = readSnapshot(work_file, error);
  if (!snapshot) diagnostics.warn("traffic-simulation", net_file.string(), error + "; no traffic");
  discardFile(work_file);
  return snapshot;
}

}  // namespace polis
