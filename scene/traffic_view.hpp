#pragma once
// The scene's traffic at one instant: SUMO's network and demand for the session's extract
// (traffic/), simulated from a warm-up start to the instant, and the vehicles placed on the
// ground as instanced models in the VehiclesModule.
#include <optional>
#include <vector>

#include "engine/renderer.hpp"
#include "city/light_sources.hpp"
#include "scene/session.hpp"
#include "traffic/traffic_simulation.hpp"

namespace polis {

// Vehicles depart from this long before the instant, so the streets hold the traffic of a
// running city (trips across a city's network take a few minutes) and not an empty start.
inline constexpr double kTrafficWarmUpS = 900;

struct TrafficOptions {
  unsigned seed = 42;
  double insertion_density = 30;  // departures per hour per km of lane
};

// Vehicles at `instant_s` seconds after local midnight; nullopt when the traffic could not be
// made (a diagnostic says why; the city renders without it).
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
