#pragma once
// Random trips over a SUMO network by sumo-tools' randomTrips.py: vehicles of one class between
// edges at least 300 m apart (less on a smaller network), more of them starting and ending at
// the network's fringe (through traffic), one departing every `period_s` or at an insertion
// density that may follow the time of day. Deterministic by seed; cached beside the network
// under a hash of the network and the parameters.
#include <filesystem>
#include <optional>
#include <string>

#include "importers/diagnostics.hpp"
#include "traffic/sumo_network.hpp"

namespace polis {

struct DemandOptions {
  double begin_s = 0, end_s = 3600;  // departures between, simulation seconds
  double period_s = 1.0;             // one departure every period (network-wide) ...
  double insertion_density = 0;      // ... unless > 0: departures per hour per km of lane
  // With insertion_density: scaled every quarter hour by dailyTrafficFactor, so that the
  // density is the day's mean and the rush hours have more.
  bool daily_profile = false;
  std::string vehicle_class = "passenger";  // SUMO vClass: passenger, bicycle, ...
  std::string prefix;                       // of the vehicle ids, to keep classes apart
  // Routed ahead by duarouter (randomTrips.py -r): a route file instead of trips, so that the
  // simulation does not route each trip when it enters (most of a city's step time otherwise).
  bool routed = true;
  unsigned seed = 42;
};

// Traffic at `time_s` (seconds after local midnight, any day) relative to the day's mean:
// a typical weekday on urban German roads, morning peak 7-9 h (about 1.7), afternoon peak
// 16-18 h (about 1.9), 0.1 at 3 h; linear between the hours' middles.
double dailyTrafficFactor(double time_s);

// The trips (or, routed, routes) file; nullopt with one "traffic-demand" diagnostic.
std::optional<std::filesystem::path> randomTrips(const SumoNetwork& network, const DemandOptions& options,
                                                 Diagnostics& diagnostics);

}  // namespace polis
