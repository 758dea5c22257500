// The stepping benchmark over one TraCI API (LIBSUMO_NAMESPACE: libsumo or libtraci), included
// by one translation unit per API: libtraci.h renames the namespace by macro.
#include <algorithm>
#include <chrono>
#include <vector>

#include "traffic/sumo_arguments.hpp"

namespace polis::stepping {

inline double medianOf(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

inline std::optional<SteppingFigures> measure(const char* name, const SteppingInput& input, std::string& error) {
  namespace api = LIBSUMO_NAMESPACE;
  using clock = std::chrono::steady_clock;
  const std::vector<std::string> args =
      sumoArguments(input.net_file, {input.trips_file}, input.begin_s, input.step_s, input.seed);
  SteppingFigures f;
  f.api = name;
  try {
    api::Simulation::start(args);
    const auto warm = clock::now();
    api::Simulation::step(input.begin_s + input.warm_up_s);
    f.warm_up_wall_s = std::chrono::duration<double>(clock::now() - warm).count();
    std::vector<double> step_ms, readback_ms;
    double vehicles = 0, stepping_s = 0;
    for (int s = 0; s < input.steps; ++s) {
      const auto t0 = clock::now();
      api::Simulation::step();
      const auto t1 = clock::now();
      const std::vector<std::string> ids = api::Vehicle::getIDList();
      double sink = 0;
      for (const std::string& id : ids) {
        const libsumo::TraCIPosition p = api::Vehicle::getPosition(id);
        sink += p.x + api::Vehicle::getAngle(id) + api::Vehicle::getSpeed(id);
      }
      const auto t2 = clock::now();
      if (sink == -1) error = "";  // keeps the reads from being optimised away
      step_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      readback_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
      vehicles += double(ids.size());
      stepping_s += std::chrono::duration<double>(t1 - t0).count();
    }
    api::Simulation::close();
    f.vehicles_mean = vehicles / input.steps;
    f.step_ms_median = medianOf(step_ms);
    f.readback_ms_median = medianOf(readback_ms);
    f.vehicle_updates_per_s = stepping_s > 0 ? vehicles / stepping_s : 0;
  } catch (const std::exception& e) {
    error = std::string(name) + ": " + e.what();
    try {
      api::Simulation::close();
    } catch (const std::exception&) {
    }
    return std::nullopt;
  }
  return f;
}

}  // namespace polis::stepping
