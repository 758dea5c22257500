#include "scene/traffic_view.hpp"

#include <cmath>
#include <functional>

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

}  // namespace polis
