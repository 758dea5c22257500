#pragma once
// The traffic at one instant, simulated in a process of its own (polis-sumo-snapshot): SUMO
// aborts its process on a failed internal assertion (SUMO 1.15 does on some networks), which
// must not take the city's render with it. The child runs the simulation through libsumo
// exactly as TrafficSimulation does and hands the vehicles back in a file.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "importers/diagnostics.hpp"
#include "traffic/traffic_simulation.hpp"

namespace polis {

struct TrafficSnapshot {
  std::vector<VehicleState> vehicles;
  std::vector<SignalApproach> signals;
};

// The traffic at `until_s`; nullopt with one "traffic-simulation" diagnostic carrying SUMO's
// last words when the child failed or was killed. `work_file` receives it on the way.
std::optional<TrafficSnapshot> simulateSnapshot(const std::filesystem::path& net_file,
                                                          const std::vector<std::filesystem::path>& route_files,
                                                          const SimulationOptions& options, double until_s,
                                                          GeoPoint origin, const std::filesystem::path& work_file,
                                                          Diagnostics& diagnostics);

// The child's side: writes the snapshot one vehicle or signal per line to `file`, and reads it back.
std::string writeSnapshot(const std::filesystem::path& file, const TrafficSnapshot& snapshot);
std::optional<TrafficSnapshot> readSnapshot(const std::filesystem::path& file, std::string& error);

}  // namespace polis
