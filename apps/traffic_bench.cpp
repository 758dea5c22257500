#include "apps/traffic_bench.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "engine/modules/vehicles_module.hpp"
#include "scene/city_inputs.hpp"
#include "scene/traffic_view.hpp"
#include "traffic/demand.hpp"
#include "traffic/stepping_bench.hpp"
#include "traffic/sumo_network.hpp"
#include "traffic/traffic_simulation.hpp"

namespace polis {
namespace {

// Departures per hour per km of lane: a quiet night, a normal day, a rush hour.
constexpr double kDensities[] = {5, 25, 60};
constexpr double kBeginS = 8 * 3600.0;

double frameMs(Renderer& renderer, const Camera& camera, const FrameOptions& options, int frames) {
  renderer.render(camera, options);  // warm-up: pipelines compile at first use
  std::vector<double> totals;
  for (int i = 0; i < frames; ++i) {
    const FrameResult frame = renderer.render(camera, options);
    for (const PassTiming& t : frame.timings)
      if (t.name == "total") totals.push_back(t.ms);
  }
  std::sort(totals.begin(), totals.end());
  return totals.empty() ? 0 : totals[totals.size() / 2];
}

nlohmann::json figuresJson(const SteppingFigures& f) {
  return {{"api", f.api},
          {"vehicles", f.vehicles_mean},
          {"warm_up_wall_s", f.warm_up_wall_s},
          {"step_ms", f.step_ms_median},
          {"readback_ms", f.readback_ms_median},
          {"vehicle_updates_per_s", f.vehicle_updates_per_s}};
}

}  // namespace

nlohmann::json runTrafficBench(Renderer& renderer, Session& session, const Camera& camera,
                               const TrafficBenchOptions& options) {
  nlohmann::json report;
  Diagnostics& diagnostics = session.diagnostics;
  const auto network = buildSumoNetwork(session.osm_file, defaultSumoCacheDir(), diagnostics,
                                        &session.city.import.streets);
  if (!network) return {{"error", "no network"}};
  std::vector<std::filesystem::path> trips_at;
  for (double density : kDensities) {
    DemandOptions demand;
    demand.begin_s = kBeginS;
    demand.end_s = kBeginS + 900;
    demand.insertion_density = density;
    demand.seed = options.seed;
    const auto trips = randomTrips(*network, demand, diagnostics);
    if (!trips) return {{"error", "no demand"}};
    trips_at.push_back(*trips);
    SteppingInput input{network->net_file, *trips, kBeginS};
    std::string error;
    const auto sumo = measureLibsumo(input, error);
    if (!sumo) {
      report["errors"].push_back(error);
      continue;
    }
    nlohmann::json level = figuresJson(*sumo);
    level["density"] = density;
    std::fprintf(stderr,
                 "traffic %g/h/km: %.0f vehicles, libsumo step %.2f ms + readback %.2f ms, %.0f vehicle "
                 "updates/s (warm-up %.1f s)\n",
                 density, sumo->vehicles_mean, sumo->step_ms_median, sumo->readback_ms_median,
                 sumo->vehicle_updates_per_s, sumo->warm_up_wall_s);
    if (density == kDensities[1]) {
      if (const auto traci = measureLibtraci(input, error)) {
        level["libtraci"] = figuresJson(*traci);
        std::fprintf(stderr, "  libtraci: step %.2f ms + readback %.2f ms (%.1fx libsumo's readback)\n",
                     traci->step_ms_median, traci->readback_ms_median,
                     traci->readback_ms_median / std::max(sumo->readback_ms_median, 1e-6));
      } else {
        level["libtraci_error"] = error;
      }
    }
    report["levels"].push_back(level);
  }

  // The frame with the middle level's traffic after its warm-up, against none.
  SimulationOptions simulation;
  simulation.begin_s = kBeginS;
  simulation.step_s = 1.0;
  simulation.seed = options.seed;
  auto sim = TrafficSimulation::start(network->net_file, {trips_at[1]}, simulation, session.frame->origin(),
                                      diagnostics);
  if (!sim) return report;
  sim->advanceTo(kBeginS + 600);
  const std::vector<VehicleState> vehicles = sim->vehicles();
  FrameOptions day = options.frame;
  day.night = 0;
  FrameOptions night = options.frame;
  night.night = 1;
  night.local_hour = 22;
  renderer.module<VehiclesModule>().set({});
  const double day_without = frameMs(renderer, camera, day, options.frames);
  const double night_without = frameMs(renderer, camera, night, options.frames);
  showVehicles(renderer, session.city, vehicles);
  const double day_with = frameMs(renderer, camera, day, options.frames);
  setCityLights(renderer, session.city.lights, vehicleLights(session.city, vehicles));
  const double night_with = frameMs(renderer, camera, night, options.frames);
  setCityLights(renderer, session.city.lights);
  report["frame"] = {{"vehicles", vehicles.size()},
                     {"day_without_ms", day_without},
                     {"day_with_ms", day_with},
                     {"day_ratio", day_with / day_without},
                     {"night_without_ms", night_without},
                     {"night_with_lights_ms", night_with},
                     {"night_ratio", night_with / night_without}};
  std::fprintf(stderr,
               "frame with %zu vehicles: day %.1f ms vs %.1f ms without (%.2fx), night with their %zu "
               "lights %.1f ms vs %.1f ms (%.2fx)\n",
               vehicles.size(), day_with, day_without, day_with / day_without, vehicles.size() * 4,
               night_with, night_without, night_with / night_without);
  return report;
}

}  // namespace polis
