#pragma once
// How well SUMO's vehicles lie on the lanes the city renders: the distance of each vehicle's
// centre to the centreline of the lane it is on, that lane taken from our street model
// (city/street_lanes.hpp) and not from SUMO's lane shapes; outside junctions. And where
// netconvert's network disagrees with the streets we render (lane counts, joined junctions).
#include <cstddef>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "importers/osm_import.hpp"
#include "traffic/net_edges.hpp"
#include "traffic/traffic_simulation.hpp"

namespace polis {

// An edge whose vehicles are off the rendered lane by more than a metre.
struct OffLaneEdge {
  std::string edge;
  std::size_t positions = 0;  // vehicle positions more than 1 m off
  double mean_m = 0;          // their mean distance
  std::string why;            // our street and SUMO's edge, side by side
};

struct LaneFitReport {
  std::size_t measured = 0;     // vehicle positions compared
  std::size_t in_junction = 0;  // on a junction's internal lane or within a junction's area
  std::size_t unknown_way = 0;  // on an edge whose OSM way the city does not have
  std::size_t extra_lane = 0;   // on a lane our street has not (SUMO has more lanes there)
  double median_m = 0, p99_m = 0, max_m = 0;
  std::vector<OffLaneEdge> worst;  // most positions off first, at most 20
};

struct NetworkAgreement {
  std::size_t edges = 0;               // normal edges with road lanes, from a way the city renders
  std::size_t lane_count_differs = 0;  // of those, with another number of road lanes than ours
  std::size_t joined_junctions = 0;    // SUMO junctions joined from several OSM nodes
};

class LaneFit {
 public:
  LaneFit(const OsmImportResult& streets, const NetEdges& net);
  // The distance for one vehicle, counted into the report; nullopt when not measured.
  std::optional<double> add(const VehicleState& vehicle);
  LaneFitReport report() const;
  NetworkAgreement agreement() const;

 private:
  const OsmImportResult& m_streets;
  const NetEdges& m_net;
  std::unordered_map<int64_t, uint32_t> m_way_index;
  std::vector<double> m_junction_radius;  // per street node: 0 unless ways meet there
  std::vector<float> m_distances;
  struct Off {
    std::size_t count = 0;
    double sum = 0;
    uint32_t way = 0;
  };
  std::unordered_map<std::string, Off> m_off;
  LaneFitReport m_counts;
};

}  // namespace polis
