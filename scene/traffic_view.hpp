#pragma once
// The scene's traffic at one instant: SUMO's network and demand for the session's extract
// (traffic/), simulated from a warm-up start to the instant, and the vehicles placed on the
// ground as instanced models in the VehiclesModule.
#include <optional>
#include <vector>

#include "engine/renderer.hpp"
#include "city/light_sources.hpp"
#include "scene/session.hpp"
#include "traffic/calibration.hpp"
#include "traffic/sumo_network.hpp"
#include "traffic/traffic_simulation.hpp"
#include "traffic/traffic_snapshot.hpp"

namespace polis {

// Vehicles depart from this long before the instant, so the streets hold the traffic of a
// running city (trips across a city's network take a few minutes) and not an empty start.
inline constexpr double kTrafficWarmUpS = 900;

// Candidate routes for calibrating a scene's cars: one every half second of the counted hour
// (7,200), so that the counted edges of a city's network lie on enough of them.
inline constexpr double kCityCandidatePeriodS = 0.5;

struct TrafficOptions {
  unsigned seed = 42;
  double insertion_density = 10;  // cars departing per hour per km of lane, the day's mean
  double bicycle_share = 0.1;     // bicycles per car, on the lanes and paths they may use
  bool daily_profile = true;      // demand follows the time of day (dailyTrafficFactor)
  // Counts by OSM way to calibrate the cars to (the instant's hour): live first, then the file.
  std::filesystem::path counts;
  std::string live_url;
};

// The scene's [traffic] settings over the defaults (its counts file resolved like its data).
TrafficOptions trafficOptionsOf(const Session& session);

// The network and demand of a scene's traffic between two instants (seconds after local
// midnight): what `polis sim prepare` makes and every simulation of the scene reuses.
struct PreparedTraffic {
  SumoNetwork network;
  std::vector<std::filesystem::path> routes;  // cars, bicycles
  double begin_s = 0, end_s = 0;
  // With counts: the cars are routeSampler's routes for the counted hour (the simulation then
  // starts at that hour), and the GEH of the calibration run.
  std::optional<Calibration> calibration;
};
std::optional<PreparedTraffic> prepareTraffic(const Session& session, double from_s, double until_s,
                                              const TrafficOptions& options, Diagnostics& diagnostics);
// How SUMO runs it: from its beginning, steps of `step_s`.
SimulationOptions simulationOptions(const PreparedTraffic& traffic, double step_s, unsigned seed);
// SUMO started on it in this process.
std::optional<TrafficSimulation> startTraffic(const Session& session, const PreparedTraffic& traffic,
                                              double step_s, unsigned seed, Diagnostics& diagnostics);

// Vehicles at `instant_s` seconds after local midnight, simulated from kTrafficWarmUpS before
// it; nullopt when the traffic could not be made (a diagnostic says why; the city renders
// without it).
std::optional<TrafficSnapshot> simulateTrafficAt(const Session& session, double instant_s,
                                                 const TrafficOptions& options, Diagnostics& diagnostics);

// A rendered traffic signal (the city's furniture) showing what SUMO's light shows the lane
// it serves: the lane whose stop line is nearest, within kSignalReachM, running along the
// signal's road, preferably toward its front (OSM leaves most signals' direction untagged, so
// the placed signal may look the other way). Its head faces that lane's traffic. Signals with
// no such lane are left as they are.
inline constexpr double kSignalReachM = 25;
struct SignalHead {
  std::size_t furniture = 0;  // index into LoadedCity::furniture
  SignalState state = SignalState::Off;
  std::string lane;
  float rotation_rad = 0;  // of the head: its front toward the lane's traffic
};
std::vector<SignalHead> signalHeads(const LoadedCity& city, const std::vector<SignalApproach>& approaches);

// The vehicles as instanced models standing on the terrain, and the signal heads' lit lenses
// (renderer.module<VehiclesModule>()).
void showVehicles(Renderer& renderer, const LoadedCity& city, const std::vector<VehicleState>& vehicles,
                  const std::vector<SignalHead>& heads = {});
// The lit lenses' glow, for night frames.
std::vector<LightSource> signalLights(const LoadedCity& city, const std::vector<SignalHead>& heads);

// Each vehicle's two headlights (spots ahead, dipped) and two tail lights (red, brighter while
// braking), on the terrain like the vehicle: for night frames, beside the city's own lights
// (setCityLights' always-on lights).
std::vector<LightSource> vehicleLights(const LoadedCity& city, const std::vector<VehicleState>& vehicles);

}  // namespace polis
