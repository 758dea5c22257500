#include "traffic/traffic_snapshot.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "support/atomic_file.hpp"
#include "traffic/sumo_tools.hpp"

namespace polis {
namespace fs = std::filesystem;

std::string writeVehicleStates(const fs::path& file, const std::vector<VehicleState>& vehicles) {
  std::string text;
  char line[512];
  for (const VehicleState& v : vehicles) {
    // Ids and SUMO's edge and lane ids hold no spaces (netconvert's and randomTrips' ids).
    std::snprintf(line, sizeof line, "%s %d %.4f %.4f %.4f %.3f %.3f %.3f %.4f %.4f %s %s %d\n", v.id.c_str(),
                  int(v.kind), v.centre.x, v.centre.y, v.heading_deg, v.length_m, v.width_m, v.height_m,
                  v.speed_mps, v.acceleration_mps2, v.edge.empty() ? "-" : v.edge.c_str(),
                  v.lane.empty() ? "-" : v.lane.c_str(), v.lane_index);
    text += line;
  }
  return writeFileAtomically(file, text);
}

std::optional<std::vector<VehicleState>> readVehicleStates(const fs::path& file, std::string& error) {
  std::ifstream in(file);
  if (!in) {
    error = file.string() + ": no vehicles written";
    return std::nullopt;
  }
  std::vector<VehicleState> vehicles;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream fields(line);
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
    vehicles.push_back(std::move(v));
  }
  return vehicles;
}

std::optional<std::vector<VehicleState>> simulateSnapshot(const fs::path& net_file,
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
  auto vehicles = readVehicleStates(work_file, error);
  if (!vehicles) diagnostics.warn("traffic-simulation", net_file.string(), error + "; no traffic");
  discardFile(work_file);
  return vehicles;
}

}  // namespace polis
