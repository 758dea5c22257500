#include "scene/traffic_view.hpp"

#include <cmath>
#include <functional>

#include <glm/geometric.hpp>

#include "engine/modules/vehicles_module.hpp"
#include "scene/vehicle_models.hpp"
#include "traffic/demand.hpp"
#include "traffic/sumo_network.hpp"

namespace polis {

std::optional<PreparedTraffic> prepareTraffic(const Session& session, double from_s, double until_s,
                                              const TrafficOptions& options, Diagnostics& diagnostics) {
  auto network = buildSumoNetwork(session.osm_file, defaultSumoCacheDir(), diagnostics, &session.city.import.streets);
  if (!network) return std::nullopt;
  PreparedTraffic traffic{*network, {}, from_s, until_s};
  DemandOptions cars;
  cars.begin_s = from_s;
  cars.end_s = until_s;
  cars.insertion_density = options.insertion_density;
  cars.daily_profile = options.daily_profile;
  cars.seed = options.seed;
  const auto car_trips = randomTrips(*network, cars, diagnostics);
  if (!car_trips) return std::nullopt;
  traffic.routes.push_back(*car_trips);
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

std::optional<TrafficSimulation> startTraffic(const Session& session, const PreparedTraffic& traffic,
                                              double step_s, unsigned seed, Diagnostics& diagnostics) {
  SimulationOptions simulation;
  simulation.begin_s = traffic.begin_s;
  simulation.step_s = step_s;
  simulation.seed = seed;
  return TrafficSimulation::start(traffic.network.net_file, traffic.routes, simulation, session.frame->origin(),
                                  diagnostics);
}

std::optional<std::vector<VehicleState>> simulateTrafficAt(const Session& session, double instant_s,
                                                           const TrafficOptions& options,
                                                           Diagnostics& diagnostics) {
  const auto traffic =
      prepareTraffic(session, std::max(0.0, instant_s - kTrafficWarmUpS), instant_s, options, diagnostics);
  if (!traffic) return std::nullopt;
  // A still image needs no finer steps than SUMO's default.
  auto sim = startTraffic(session, *traffic, 1.0, options.seed, diagnostics);
  if (!sim) return std::nullopt;
  sim->advanceTo(instant_s);
  return sim->vehicles();
}

void showVehicles(Renderer& renderer, const LoadedCity& city, const std::vector<VehicleState>& vehicles) {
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
    const double z = city.terrain ? city.terrain->heightAt(v.centre.x, v.centre.y) : 0.0;
    InstancePlacement p;
    p.position = glm::vec3(glm::dvec3(v.centre, z));
    p.height_m = float(models[model].height_m);
    p.horizontal_scale_m = float(models[model].height_m);
    // The model faces +X; the instance turns it counter-clockwise from east, a compass heading
    // clockwise from north.
    p.rotation_rad = float((90.0 - v.heading_deg) * M_PI / 180.0);
    placements[model].push_back(p);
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
    const double z = city.terrain ? city.terrain->heightAt(v.centre.x, v.centre.y) : 0.0;
    const double half_length = 0.5 * v.length_m, half_track = 0.5 * v.width_m - 0.25;
    if (v.kind == VehicleKind::Bicycle) {
      // One dynamo lamp ahead and one red reflector light behind.
      LightSource head;
      head.position = glm::vec3(glm::dvec3(v.centre + ahead * half_length, z + 0.8));
      head.colour = {1.0f, 0.95f, 0.85f};
      head.intensity = 4;
      head.range_m = 10;
      head.direction = glm::normalize(glm::vec3(float(ahead.x), float(ahead.y), -0.15f));
      head.spot_outer_deg = 30;
      head.spot_inner_deg = 12;
      head.glow_radius_m = 0.05f;
      head.kind = LightKind::Synthetic;
      lights.push_back(head);
      LightSource tail;
      tail.position = glm::vec3(glm::dvec3(v.centre - ahead * half_length, z + 0.7));
      tail.colour = {1.0f, 0.04f, 0.02f};
      tail.intensity = 0.3f;
      tail.range_m = 2.5f;
      tail.glow_radius_m = 0.04f;
      tail.kind = LightKind::Synthetic;
      lights.push_back(tail);
      continue;
    }
    for (double side : {-1.0, 1.0}) {
      LightSource head;
      const glm::dvec2 at = v.centre + ahead * half_length + right * (side * half_track);
      head.position = glm::vec3(glm::dvec3(at, z + 0.65));
      head.colour = {1.0f, 0.93f, 0.8f};
      head.intensity = 30;
      head.range_m = 30;
      // Dipped: a few degrees down, so the beam meets the road some 10 m ahead.
      head.direction = glm::normalize(glm::vec3(float(ahead.x), float(ahead.y), -0.1f));
      head.spot_outer_deg = 32;
      head.spot_inner_deg = 14;
      head.glow_radius_m = 0.1f;
      head.kind = LightKind::Synthetic;
      lights.push_back(head);

      LightSource tail;
      const glm::dvec2 back = v.centre - ahead * half_length + right * (side * half_track);
      const bool braking = v.acceleration_mps2 < kBrakingMps2;
      tail.position = glm::vec3(glm::dvec3(back, z + 0.8));
      tail.colour = {1.0f, 0.04f, 0.02f};
      tail.intensity = braking ? 2.0f : 0.4f;
      tail.range_m = braking ? 6.0f : 3.0f;
      tail.glow_radius_m = braking ? 0.09f : 0.06f;
      tail.kind = LightKind::Synthetic;
      lights.push_back(tail);
    }
  }
  return lights;
}

}  // namespace polis
