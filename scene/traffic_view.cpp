#include "scene/traffic_view.hpp"

#include <cmath>
#include <unistd.h>
#include <functional>
#include <limits>

#include <glm/geometric.hpp>

#include "engine/modules/vehicles_module.hpp"
#include "scene/data_paths.hpp"
#include "scene/vehicle_models.hpp"
#include "support/atomic_file.hpp"
#include "support/fnv1a.hpp"
#include "traffic/demand.hpp"
#include "traffic/live_counts.hpp"
#include "traffic/sumo_network.hpp"
#include "traffic/traffic_snapshot.hpp"
#include "traffic/way_counts.hpp"

namespace polis {

namespace {

// The cars of the counted hour that holds `instant_s`, calibrated to the counts: routeSampler's
// routes, cached under the network, the counts and the seed. nullopt (with a warning) when
// there are no counts for that hour; the demand is then random.
std::optional<std::pair<std::filesystem::path, Calibration>> calibratedCars(const SumoNetwork& network,
                                                                            double instant_s,
                                                                            const TrafficOptions& options,
                                                                            Diagnostics& diagnostics) {
  std::optional<std::vector<WayCount>> by_way;
  if (!options.live_url.empty()) {
    LiveCountsOptions live;
    live.cache_dir = defaultSumoCacheDir() / "live";
    by_way = fetchLiveCounts(options.live_url, live, diagnostics);
  }
  if (!by_way && !options.counts.empty()) by_way = readWayCountsCsv(options.counts, diagnostics);
  if (!by_way) return std::nullopt;
  std::string error;
  const auto net = readNetEdges(network.net_file, error);
  if (!net) {
    diagnostics.warn("traffic-counts", network.net_file.string(), error);
    return std::nullopt;
  }
  const int hour = int(std::fmod(instant_s / 3600.0, 24.0));
  const auto counts = edgeCountsForHour(*by_way, hour, *net, diagnostics);
  if (!counts) return std::nullopt;
  char key[64];
  std::snprintf(key, sizeof key, "%s.calibrated-%016llx", network.hash.c_str(),
                static_cast<unsigned long long>(fnv1a(edgeCountsXml(*counts) + std::to_string(options.seed))));
  const std::filesystem::path work = network.net_file.parent_path() / key;
  const std::filesystem::path routes = work / "sampled.rou.xml", done = work / "calibrated";
  if (std::filesystem::exists(done) && std::filesystem::exists(routes)) return std::make_pair(routes, Calibration{});
  CalibrationOptions calibration;
  calibration.seed = options.seed;
  calibration.candidate_period_s = kCityCandidatePeriodS;
  auto result = calibrateToCounts(network.net_file, *counts, calibration, work, diagnostics);
  if (!result) return std::nullopt;
  writeFileAtomically(done, "GEH < 5 on " + std::to_string(result->calibrated_share) + " of the counted edges\n");
  return std::make_pair(routes, *result);
}

}  // namespace

TrafficOptions trafficOptionsOf(const Session& session) {
  TrafficOptions options;
  if (!session.scene.traffic) return options;
  const SceneTraffic& t = *session.scene.traffic;
  options.seed = t.seed.value_or(options.seed);
  options.insertion_density = t.density.value_or(options.insertion_density);
  options.bicycle_share = t.bicycles.value_or(options.bicycle_share);
  options.live_url = t.live;
  if (!t.counts.empty()) {
    const DataLookup lookup = findDataFile(t.counts, session.scene.file.parent_path());
    options.counts = lookup.found.value_or(t.counts);  // a missing file is reported when read
  }
  return options;
}

std::optional<PreparedTraffic> prepareTraffic(const Session& session, double from_s, double until_s,
                                              const TrafficOptions& options, Diagnostics& diagnostics) {
  // SUMO gets a flat network also where the city has terrain: netconvert's --osm.elevation
  // with our DEM's heights made SUMO 1.15 fail an internal assertion on Monaco
  // (MSLane::resetPartialOccupation) within half an hour, bridges and tunnels interpolated and
  // the sublane model on or not. The vehicles stand on the rendered terrain instead
  // (showVehicles: height and pitch from the DEM under their ends).
  auto network =
      buildSumoNetwork(session.osm_file, defaultSumoCacheDir(), diagnostics, &session.city.import.streets);
  if (!network) return std::nullopt;
  PreparedTraffic traffic{*network, {}, from_s, until_s, std::nullopt};
  if (!options.counts.empty() || !options.live_url.empty()) {
    if (auto cars = calibratedCars(*network, until_s, options, diagnostics)) {
      traffic.routes.push_back(cars->first);
      traffic.calibration = cars->second;
      traffic.begin_s = std::floor(until_s / 3600.0) * 3600.0;
    }
  }
  DemandOptions cars;
  cars.begin_s = traffic.begin_s;
  cars.end_s = until_s;
  cars.insertion_density = options.insertion_density;
  cars.daily_profile = options.daily_profile;
  cars.seed = options.seed;
  if (!traffic.calibration) {
    const auto car_trips = randomTrips(*network, cars, diagnostics);
    if (!car_trips) return std::nullopt;
    traffic.routes.push_back(*car_trips);
  }
  if (options.bicycle_share > 0) {
    DemandOptions bicycles = cars;
    bicycles.vehicle_class = "bicycle";
    bicycles.prefix = "bike";
    bicycles.insertion_density = options.insertion_density * options.bicycle_share;
    // Without bicycles the cars still run: a network with no cycling edges is no failure.
    Diagnostics ignored;
    if (const auto trips = randomTrips(*network, bicycles, ignored)) traffic.routes.push_back(*trips);
  }
  return traffic;
}

SimulationOptions simulationOptions(const PreparedTraffic& traffic, double step_s, unsigned seed) {
  SimulationOptions simulation;
  simulation.begin_s = traffic.begin_s;
  simulation.step_s = step_s;
  simulation.seed = seed;
  return simulation;
}

std::optional<TrafficSimulation> startTraffic(const Session& session, const PreparedTraffic& traffic,
                                              double step_s, unsigned seed, Diagnostics& diagnostics) {
  const SimulationOptions simulation = simulationOptions(traffic, step_s, seed);
  return TrafficSimulation::start(traffic.network.net_file, traffic.routes, simulation, session.frame->origin(),
                                  diagnostics);
}

std::optional<TrafficSnapshot> simulateTrafficAt(const Session& session, double instant_s,
                                                 const TrafficOptions& options, Diagnostics& diagnostics) {
  const auto traffic =
      prepareTraffic(session, std::max(0.0, instant_s - kTrafficWarmUpS), instant_s, options, diagnostics);
  if (!traffic) return std::nullopt;
  // A still image needs no finer steps than SUMO's default. In a process of its own, so that
  // SUMO failing an internal assertion costs the traffic, not the render.
  SimulationOptions simulation = simulationOptions(*traffic, 1.0, options.seed);
  const std::filesystem::path work =
      traffic->network.net_file.parent_path() / ("snapshot-" + std::to_string(getpid()) + ".txt");
  return simulateSnapshot(traffic->network.net_file, traffic->routes, simulation, instant_s,
                          session.frame->origin(), work, diagnostics);
}

namespace {

double groundAt(const LoadedCity& city, glm::dvec2 p) {
  return city.terrain ? city.terrain->heightAt(p.x, p.y) : 0.0;
}

// The way a signal's front looks (its model faces -Y, turned by the instance's rotation).
glm::dvec2 frontOf(const FurnitureInstance& f) { return {std::sin(f.rotation_rad), -std::cos(f.rotation_rad)}; }

// A point light of ours (not the city's), glowing where it is seen.
LightSource glowLight(glm::dvec3 at, glm::vec3 colour, float intensity, float range_m, float glow_m) {
  LightSource l;
  l.position = glm::vec3(at);
  l.colour = colour;
  l.intensity = intensity;
  l.range_m = range_m;
  l.glow_radius_m = glow_m;
  l.kind = LightKind::Synthetic;
  return l;
}

// The same, a spot ahead along `ahead`, tilted down by `down` (of a unit length).
LightSource beam(LightSource l, glm::dvec2 ahead, float down, float outer_deg, float inner_deg) {
  l.direction = glm::normalize(glm::vec3(float(ahead.x), float(ahead.y), -down));
  l.spot_outer_deg = outer_deg;
  l.spot_inner_deg = inner_deg;
  return l;
}

constexpr glm::vec3 kTailRed{1.0f, 0.04f, 0.02f};

}  // namespace

std::vector<SignalHead> signalHeads(const LoadedCity& city, const std::vector<SignalApproach>& approaches) {
  std::vector<SignalHead> heads;
  for (std::size_t i = 0; i < city.furniture.size(); ++i) {
    const FurnitureInstance& f = city.furniture[i];
    if (f.kind != FurnitureKind::TrafficSignals) continue;
    const glm::dvec2 at(f.position.x, f.position.y), front = frontOf(f);
    const SignalApproach* best = nullptr;
    double best_score = std::numeric_limits<double>::infinity();
    for (const SignalApproach& a : approaches) {
      const double facing = glm::dot(a.direction, -front);  // 1: its traffic sees the front
      const double distance = glm::length(a.stop_line - at);
      if (a.state == SignalState::Off || std::abs(facing) < 0.7 || distance >= kSignalReachM) continue;
      // A lane behind the signal's back only when none faces its front.
      const double score = distance + (facing > 0 ? 0.0 : kSignalReachM);
      if (score < best_score) best_score = score, best = &a;
    }
    if (best) {
      const glm::dvec2 d = best->direction;
      heads.push_back({i, best->state, best->lane, float(std::atan2(-d.x, d.y))});
    }
  }
  return heads;
}

std::vector<LightSource> signalLights(const LoadedCity& city, const std::vector<SignalHead>& heads) {
  std::vector<LightSource> lights;
  for (const SignalHead& h : heads) {
    const FurnitureInstance& f = city.furniture[h.furniture];
    const glm::dvec2 front(std::sin(h.rotation_rad), -std::cos(h.rotation_rad));
    const double scale = f.height_m / kSignalPoleHeightM;
    const double z = f.position.z + kSignalLensCentreM[int(h.state)] * scale;
    const glm::dvec2 at = glm::dvec2(f.position.x, f.position.y) + front * ((kSignalLensFrontM + 0.05) * scale);
    const glm::vec3 colour = h.state == SignalState::Red     ? glm::vec3(1.0f, 0.05f, 0.02f)
                             : h.state == SignalState::Amber ? glm::vec3(1.0f, 0.55f, 0.0f)
                                                             : glm::vec3(0.1f, 1.0f, 0.45f);
    lights.push_back(glowLight(glm::dvec3(at, z), colour, 1.5f, 4, 0.1f));
  }
  return lights;
}

void showVehicles(Renderer& renderer, const LoadedCity& city, const std::vector<VehicleState>& vehicles,
                  const std::vector<SignalHead>& heads) {
  std::vector<VehicleModel> models;
  for (int c = 0; c < kCarColours; ++c) models.push_back(carModel(c));
  models.push_back(busModel());
  const std::size_t bus = models.size() - 1;
  models.push_back(bicycleModel());
  const std::size_t bicycle = models.size() - 1;
  std::vector<std::vector<InstancePlacement>> placements(models.size());
  for (const VehicleState& v : vehicles) {
    const std::size_t model = v.kind == VehicleKind::Bus       ? bus
                              : v.kind == VehicleKind::Bicycle ? bicycle
                                                               : std::hash<std::string>{}(v.id) % kCarColours;
    // Wheels on the ground: the model pitched along the terrain between its ends.
    const double h = v.heading_deg * M_PI / 180.0;
    const glm::dvec2 half = 0.5 * v.length_m * glm::dvec2(std::sin(h), std::cos(h));
    const double z_front = groundAt(city, v.centre + half), z_back = groundAt(city, v.centre - half);
    InstancePlacement p;
    p.position = glm::vec3(glm::dvec3(v.centre, 0.5 * (z_front + z_back)));
    p.pitch_rad = float(std::atan2(z_front - z_back, v.length_m));
    p.height_m = float(models[model].height_m);
    p.horizontal_scale_m = float(models[model].height_m);
    // The model faces +X; the instance turns it counter-clockwise from east, a compass heading
    // clockwise from north.
    p.rotation_rad = float((90.0 - v.heading_deg) * M_PI / 180.0);
    placements[model].push_back(p);
  }
  // Each head in its state.
  const std::size_t first_lens = models.size();
  for (SignalState lit : {SignalState::Red, SignalState::Amber, SignalState::Green})
    models.push_back(signalHeadModel(int(lit)));
  placements.resize(models.size());
  for (const SignalHead& h : heads) {
    const FurnitureInstance& f = city.furniture[h.furniture];
    InstancePlacement p;
    p.position = f.position;
    p.height_m = f.height_m;
    p.horizontal_scale_m = f.height_m;
    p.rotation_rad = h.rotation_rad;
    placements[first_lens + std::size_t(h.state)].push_back(p);
  }
  std::vector<InstancedMesh> meshes;
  for (std::size_t m = 0; m < models.size(); ++m) {
    if (placements[m].empty()) continue;
    InstancedMesh mesh;
    mesh.vertices = models[m].vertices;
    mesh.indices = models[m].indices;
    mesh.instances = placements[m];
    mesh.lod_distances_m[0] = 150;
    mesh.lod_distances_m[1] = 400;
    meshes.push_back(mesh);
  }
  renderer.module<VehiclesModule>().set(meshes);
}

std::vector<LightSource> vehicleLights(const LoadedCity& city, const std::vector<VehicleState>& vehicles) {
  // Deceleration beyond this shows the brake lights (SUMO's comfortable braking is 4.5 m/s^2).
  constexpr double kBrakingMps2 = -0.5;
  std::vector<LightSource> lights;
  lights.reserve(vehicles.size() * 4);
  for (const VehicleState& v : vehicles) {
    const double h = v.heading_deg * M_PI / 180.0;
    const glm::dvec2 ahead(std::sin(h), std::cos(h)), right(std::cos(h), -std::sin(h));
    const double z = groundAt(city, v.centre);
    const double half_length = 0.5 * v.length_m, half_track = 0.5 * v.width_m - 0.25;
    const glm::dvec2 front = v.centre + ahead * half_length, back = v.centre - ahead * half_length;
    if (v.kind == VehicleKind::Bicycle) {
      // One dynamo lamp ahead and one red reflector light behind.
      lights.push_back(
          beam(glowLight(glm::dvec3(front, z + 0.8), {1.0f, 0.95f, 0.85f}, 4, 10, 0.05f), ahead, 0.15f, 30, 12));
      lights.push_back(glowLight(glm::dvec3(back, z + 0.7), kTailRed, 0.3f, 2.5f, 0.04f));
      continue;
    }
    const bool braking = v.acceleration_mps2 < kBrakingMps2;
    for (double side : {-1.0, 1.0}) {
      const glm::dvec2 across = right * (side * half_track);
      // Dipped: a few degrees down, so the beam meets the road some 10 m ahead.
      lights.push_back(beam(glowLight(glm::dvec3(front + across, z + 0.65), {1.0f, 0.93f, 0.8f}, 30, 30, 0.1f),
                            ahead, 0.1f, 32, 14));
      lights.push_back(glowLight(glm::dvec3(back + across, z + 0.8), kTailRed, braking ? 2.0f : 0.4f,
                                 braking ? 6.0f : 3.0f, braking ? 0.09f : 0.06f));
    }
  }
  return lights;
}

}  // namespace polis
