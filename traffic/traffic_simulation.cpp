#include "traffic/traffic_simulation.hpp"

#include <cmath>
#include <unordered_map>

#include <glm/geometric.hpp>

#include <libsumo/libsumo.h>

#include "traffic/sumo_arguments.hpp"

namespace polis {
namespace fs = std::filesystem;
namespace {

VehicleKind kindOf(const std::string& vehicle_class) {
  if (vehicle_class == "bus" || vehicle_class == "coach") return VehicleKind::Bus;
  if (vehicle_class == "truck" || vehicle_class == "trailer") return VehicleKind::Truck;
  if (vehicle_class == "delivery") return VehicleKind::Van;
  if (vehicle_class == "bicycle") return VehicleKind::Bicycle;
  return VehicleKind::Car;
}

}  // namespace

TrafficSimulation::TrafficSimulation(NetProjection projection) : m_projection(std::move(projection)) {}

TrafficSimulation::TrafficSimulation(TrafficSimulation&& other) noexcept
    : m_projection(std::move(other.m_projection)), m_open(other.m_open) {
  other.m_open = false;
}

TrafficSimulation::~TrafficSimulation() {
  if (!m_open) return;
  try {
    libsumo::Simulation::close();
  } catch (const std::exception&) {
    // Closing a simulation that failed has nothing left to report.
  }
}

std::optional<TrafficSimulation> TrafficSimulation::start(const fs::path& net_file, const std::vector<fs::path>& route_files,
                                                          const SimulationOptions& options, GeoPoint origin,
                                                          Diagnostics& diagnostics) {
  std::string error;
  const std::optional<NetLocation> location = readNetLocation(net_file, error);
  if (!location) {
    diagnostics.warn("traffic-simulation", net_file.string(), error + "; no traffic");
    return std::nullopt;
  }
  const std::vector<std::string> args =
      sumoArguments(net_file, route_files, options.begin_s, options.step_s, options.seed);
  try {
    libsumo::Simulation::start(args);
  } catch (const std::exception& e) {
    diagnostics.warn("traffic-simulation", net_file.string(), std::string("SUMO did not start: ") + e.what());
    return std::nullopt;
  }
  return TrafficSimulation(NetProjection(*location, origin));
}

void TrafficSimulation::advanceTo(double t_s) {
  if (libsumo::Simulation::getTime() < t_s) libsumo::Simulation::step(t_s);
}

double TrafficSimulation::time() const { return libsumo::Simulation::getTime(); }

std::vector<VehicleState> TrafficSimulation::vehicles() const {
  std::vector<VehicleState> out;
  for (const std::string& id : libsumo::Vehicle::getIDList()) {
    VehicleState v;
    v.id = id;
    const libsumo::TraCIPosition front = libsumo::Vehicle::getPosition(id);
    const double angle = libsumo::Vehicle::getAngle(id);
    v.length_m = libsumo::Vehicle::getLength(id);
    v.width_m = libsumo::Vehicle::getWidth(id);
    v.height_m = libsumo::Vehicle::getHeight(id);
    v.kind = kindOf(libsumo::Vehicle::getVehicleClass(id));
    v.speed_mps = libsumo::Vehicle::getSpeed(id);
    v.acceleration_mps2 = libsumo::Vehicle::getAcceleration(id);
    v.edge = libsumo::Vehicle::getRoadID(id);
    v.lane = libsumo::Vehicle::getLaneID(id);
    v.lane_index = libsumo::Vehicle::getLaneIndex(id);
    // Navigational degrees: the direction of travel is (sin a, cos a) in the net's x east,
    // y north. UTM north differs from true north by the meridian convergence, which the
    // projection of a point half a length back takes care of.
    const double a = angle * M_PI / 180.0;
    const glm::dvec2 front_net(front.x, front.y);
    const glm::dvec2 back_net = front_net - 0.5 * v.length_m * glm::dvec2(std::sin(a), std::cos(a));
    const glm::dvec2 front_local = m_projection.toLocal(front_net);
    v.centre = m_projection.toLocal(back_net);
    const glm::dvec2 dir = front_local - v.centre;
    v.heading_deg = std::fmod(std::atan2(dir.x, dir.y) * 180.0 / M_PI + 360.0, 360.0);
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<SignalApproach> TrafficSimulation::signalApproaches() const {
  std::vector<SignalApproach> out;
  std::unordered_map<std::string, std::size_t> by_lane;
  for (const std::string& tls : libsumo::TrafficLight::getIDList()) {
    const std::string state = libsumo::TrafficLight::getRedYellowGreenState(tls);
    const auto links = libsumo::TrafficLight::getControlledLinks(tls);
    for (std::size_t i = 0; i < links.size() && i < state.size(); ++i) {
      const char c = state[i];
      const SignalState shown = (c == 'G' || c == 'g')             ? SignalState::Green
                                : (c == 'y' || c == 'Y' || c == 'u') ? SignalState::Amber
                                : (c == 'r' || c == 'R' || c == 's') ? SignalState::Red
                                                                     : SignalState::Off;
      for (const libsumo::TraCILink& link : links[i]) {
        auto [at, added] = by_lane.emplace(link.fromLane, out.size());
        if (added) {
          SignalApproach a;
          a.lane = link.fromLane;
          const libsumo::TraCIPositionVector shape = libsumo::Lane::getShape(link.fromLane);
          if (shape.value.size() < 2) {
            by_lane.erase(at);
            continue;
          }
          const auto& p1 = shape.value.back();
          const auto& p0 = shape.value[shape.value.size() - 2];
          a.stop_line = m_projection.toLocal({p1.x, p1.y});
          const glm::dvec2 before = m_projection.toLocal({p0.x, p0.y});
          const glm::dvec2 d = a.stop_line - before;
          a.direction = glm::length(d) > 1e-9 ? d / glm::length(d) : glm::dvec2(0, 1);
          a.state = shown;
          out.push_back(a);
          continue;
        }
        // The most permissive of the lane's movements.
        SignalState& current = out[at->second].state;
        if (shown != SignalState::Off && (current == SignalState::Off || int(shown) > int(current))) current = shown;
      }
    }
  }
  return out;
}

}  // namespace polis
