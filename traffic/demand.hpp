#pragma once
// Random trips over a SUMO network by sumo-tools' randomTrips.py: passenger cars between edges
// at least 300 m apart (less on a smaller network), more of them starting and ending at the network's
// fringe (through traffic), one departing every `period_s`. Deterministic by seed; cached
// beside the network under a hash of the network and the parameters.
#include <filesystem>
#include <optional>

#include "importers/diagnostics.hpp"
#include "traffic/sumo_network.hpp"

namespace polis {

struct DemandOptions {
  double begin_s = 0, end_s = 3600;  // departures between, simulation seconds
  double period_s = 1.0;             // one departure every period (network-wide) ...
  double insertion_density = 0;      // ... unless > 0: departures per hour per km of lane
  unsigned seed = 42;
};

// The trips file; nullopt with one "traffic-demand" diagnostic.
std::optional<std::filesystem::path> randomTrips(const SumoNetwork& network, const DemandOptions& options,
                                                 Diagnostics& diagnostics);

}  // namespace polis
