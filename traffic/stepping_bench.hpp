#pragma once
// How fast SUMO steps a network and hands back what the renderer needs per vehicle (position,
// angle, speed), in process through libsumo or over TraCI's socket through libtraci: the
// traffic benchmark's figures (polis bench --traffic). Each run starts its own simulation.
#include <filesystem>
#include <optional>
#include <string>

namespace polis {

struct SteppingInput {
  std::filesystem::path net_file, trips_file;
  double begin_s = 0;
  double warm_up_s = 600;  // simulated before measuring, so the network is full
  int steps = 60;
  double step_s = 1.0;
  unsigned seed = 42;
};

struct SteppingFigures {
  std::string api;  // "libsumo" or "libtraci"
  double warm_up_wall_s = 0;
  double vehicles_mean = 0;
  double step_ms_median = 0;      // Simulation::step
  double readback_ms_median = 0;  // position, angle and speed of every vehicle
  double vehicle_updates_per_s = 0;  // vehicles moved per second of stepping
};

std::optional<SteppingFigures> measureLibsumo(const SteppingInput& input, std::string& error);
std::optional<SteppingFigures> measureLibtraci(const SteppingInput& input, std::string& error);

}  // namespace polis
