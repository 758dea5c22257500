#include "scene/traffic_view.hpp"

#include <cmath>
#include <functional>

#include <glm/geometric.hpp>

#include "engine/modules/vehicles_module.hpp"
#include "scene/vehicle_models.hpp"
#include "traffic/demand.hpp"
#include "traffic/sumo_network.hpp"

namespace polis {

std::optional<std::vector<VehicleState>> simulateTrafficAt(const Session& session, double instant_s,
                                                           const TrafficOptions& options,
                                                           Diagnostics& diagnostics) {
  const auto network = buildSumoNetwork(session.osm_file, defaultSumoCacheDir(), diagnostics);
  if (!network) return std::nullopt;
  DemandOptions demand;
  demand.begin_s = std::max(0.0, instant_s - kTrafficWarmUpS);
  demand.end_s = instant_s;
  demand.insertion_density = options.insertion_density;
  demand.seed = options.seed;
  const auto trips = randomTrips(*network, demand, diagnostics);
  if (!trips) return std::nullopt;
  SimulationOptions simulation;
  simulation.begin_s = demand.begin_s;
  simulation.step_s = 1.0;  // a still image needs no finer steps than SUMO's default
  simulation.seed = options.seed;
  auto sim = TrafficSimulation::start(network->net_file, *trips, simulation, session.frame->origin(), diagnostics);
  if (!sim) return std::nullopt;
  sim->advanceTo(instant_s);
  return sim->vehicles();
}

void showVehicles(Renderer& renderer, const LoadedCity& city, const std::vector<VehicleState>& vehicles) {
  std::vector<VehicleModel> models;
  for (int c = 0; c < kCarColours; ++c) models.push_back(carModel(c));
  models.push_back(busModel());
  const std::size_t bus = models.size() - 1;
  std::vector<std::vector<InstancePlacement>> placements(models.size());
  for (const VehicleState& v : vehicles) {
    const std::size_t model =
        v.kind == VehicleKind::Bus ? bus : std::hash<std::string>{}(v.id) % kCarColours;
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
