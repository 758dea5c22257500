#pragma once
// The simulation, in process through libsumo (one per process: libsumo holds one network).
// Vehicles are read back in the scene's local frame: SUMO reports the front bumper and a
// navigational angle (degrees clockwise from north); a VehicleState holds the vehicle's centre
// and its compass heading.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "importers/diagnostics.hpp"
#include "traffic/net_projection.hpp"

namespace polis {

enum class VehicleKind : uint8_t { Car, Van, Bus, Truck, Bicycle };

struct VehicleState {
  std::string id;
  VehicleKind kind = VehicleKind::Car;
  glm::dvec2 centre{0};  // local metres
  double heading_deg = 0;  // compass: 0 north, 90 east
  double length_m = 4.5, width_m = 1.8, height_m = 1.5;
  double speed_mps = 0, acceleration_mps2 = 0;
  std::string edge, lane;  // SUMO's ids (edges are OSM way ids, reverse ones with a leading '-')
  int lane_index = 0;      // on the edge, 0 rightmost (a sidewalk, when the edge has one)
};

// What a signal shows the traffic on one lane that a traffic light controls, where that lane
// meets its stop line: green when any of its movements may go, else amber when one is about to
// change, else red.
enum class SignalState : uint8_t { Red, Amber, Green, Off };
struct SignalApproach {
  std::string lane;           // SUMO's lane id
  glm::dvec2 stop_line{0};    // the lane's end, local metres
  glm::dvec2 direction{0};    // of travel there, unit
  SignalState state = SignalState::Off;
};

struct SimulationOptions {
  double begin_s = 0;
  double step_s = 0.5;
  unsigned seed = 42;
};

class TrafficSimulation {
 public:
  // Starts SUMO on the network and route files (trips, routes, flows); nullopt with one
  // "traffic-simulation" diagnostic.
  static std::optional<TrafficSimulation> start(const std::filesystem::path& net_file,
                                                const std::vector<std::filesystem::path>& route_files,
                                                const SimulationOptions& options, GeoPoint origin,
                                                Diagnostics& diagnostics);
  TrafficSimulation(TrafficSimulation&&) noexcept;
  TrafficSimulation& operator=(TrafficSimulation&&) = delete;
  ~TrafficSimulation();  // closes the simulation

  // Steps until simulation time `t_s` (no step when already there).
  void advanceTo(double t_s);
  double time() const;
  std::vector<VehicleState> vehicles() const;
  std::vector<SignalApproach> signalApproaches() const;
  const NetProjection& projection() const { return m_projection; }

 private:
  explicit TrafficSimulation(NetProjection projection);
  NetProjection m_projection;
  bool m_open = true;
};

}  // namespace polis
