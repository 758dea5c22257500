#pragma once
// The scene's traffic at one instant: SUMO's network and demand for the session's extract
// (traffic/), simulated from a warm-up start to the instant, and the vehicles placed on the
// ground as instanced models in the VehiclesModule.
#include <optional>
#include <vector>

#include "engine/renderer.hpp"
#include "city/light_sources.hpp"
#include "scene/session.hpp"
#include "traffic/sumo_network.hpp"
#include "traffic/traffic_simulation.hpp"

namespace polis {

// Vehicles depart from this long before the instant, so the streets hold the traffic of a
// running city (trips across a city's network take a few minutes) and not an empty start.
inline constexpr double kTrafficWarmUpS = 900;

struct TrafficOptions {
  unsigned seed = 42;
  double insertion_density = 10;  // cars departing per hour per km of lane, the day's mean
  double bicycle_share = 0.1;     // bicycles per car, on the lanes and paths they may use
  bool daily_profile = true;      // demand follows the time of day (dailyTrafficFactor)
};

// The network and demand of a scene's traffic between two instants (seconds after local
// midnight): what `polis sim prepare` makes and every simulation of the scene reuses.
struct PreparedTraffic {
  SumoNetwork network;
  std::vector<std::filesystem::path> routes;  // cars, bicycles
  double begin_s = 0, end_s = 0;
};
std::optional<PreparedTraffic> prepareTraffic(const Session& session, double from_s, double until_s,
                                              const TrafficOptions& options, Diagnostics& diagnostics);
// SUMO started on it at its beginning, with steps of `step_s`.
std::optional<TrafficSimulation> startTraffic(const Session& session, const PreparedTraffic& traffic,
                                              double step_s, unsigned seed, Diagnostics& diagnostics);

// Vehicles at `instant_s` seconds after local midnight, simulated from kTrafficWarmUpS before
// it; nullopt when the traffic could not be made (a diagnostic says why; the city renders
// without it).
std::optional<std::vector<VehicleState>> simulateTrafficAt(const Session& session, double instant_s,
                                                           const TrafficOptions& options,
                                                           Diagnostics& diagnostics);

// The vehicles as instanced models standing on the terrain (renderer.module<VehiclesModule>()).
void showVehicles(Renderer& renderer, const LoadedCity& city, const std::vector<VehicleState>& vehicles);

// Each vehicle's two headlights (spots ahead, dipped) and two tail lights (red, brighter while
// braking), on the terrain like the vehicle: for night frames, beside the city's own lights
// (setCityLights' always-on lights).
std::vector<LightSource> vehicleLights(const LoadedCity& city, const std::vector<VehicleState>& vehicles);

}  // namespace polis
