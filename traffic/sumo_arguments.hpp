#pragma once
// The command line every simulation of ours runs SUMO with (libsumo in process, libtraci's
// probe, the calibration run), so the benchmark measures what a render simulates.
#include <filesystem>
#include <string>
#include <vector>

namespace polis {

inline std::vector<std::string> sumoArguments(const std::filesystem::path& net_file,
                                              const std::vector<std::filesystem::path>& route_files,
                                              double begin_s, double step_s, unsigned seed) {
  std::string routes;
  for (const auto& file : route_files) routes += (routes.empty() ? "" : ",") + file.string();
  return {"sumo", "-n", net_file.string(), "-r", routes, "--begin", std::to_string(begin_s),
          "--step-length", std::to_string(step_s), "--seed", std::to_string(seed), "--no-step-log", "true",
          "--no-warnings", "true", "--ignore-route-errors", "true",
          // A vehicle stuck for five minutes (a gridlock at a joined junction) jumps ahead.
          "--time-to-teleport", "300", "--collision.action", "warn", "--default.speeddev", "0.1"};
}

}  // namespace polis
