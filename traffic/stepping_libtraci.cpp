// libtraci's figures from polis-traci-probe, a process without libsumo (traci_probe.cpp).
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "traffic/stepping_bench.hpp"
#include "traffic/sumo_tools.hpp"

namespace polis {

std::optional<SteppingFigures> measureLibtraci(const SteppingInput& input, std::string& error) {
  const std::filesystem::path log = std::filesystem::temp_directory_path() / "polis-traci-probe.log";
  const ToolRun run = runTool({POLIS_TRACI_PROBE, input.net_file.string(), input.trips_file.string(),
                               std::to_string(input.begin_s), std::to_string(input.warm_up_s),
                               std::to_string(input.steps), std::to_string(input.step_s),
                               std::to_string(input.seed)},
                              log);
  std::filesystem::remove(log);
  SteppingFigures f;
  // The probe's one line of figures comes last, after anything SUMO printed.
  const std::size_t figures = run.log.rfind("libtraci ");
  std::istringstream line(figures == std::string::npos ? std::string() : run.log.substr(figures));
  if (run.exit_code != 0 || !(line >> f.api >> f.vehicles_mean >> f.warm_up_wall_s >> f.step_ms_median >>
                              f.readback_ms_median >> f.vehicle_updates_per_s)) {
    error = "libtraci probe failed (exit " + std::to_string(run.exit_code) + "): " + logTail(run.log, 3);
    return std::nullopt;
  }
  return f;
}

}  // namespace polis
