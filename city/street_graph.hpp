#pragma once
// Adjacency over the imported street records: which ways meet at each node, and where the
// carriageways form junctions. For markings (no dashes across junctions, stop lines before
// them) and, later, for routing in the traffic simulation.
#include <cstdint>
#include <span>
#include <vector>

#include "importers/street_record.hpp"

namespace polis {

struct StreetIncidence {
  uint32_t way = 0;    // index into the streets
  uint32_t index = 0;  // position of the node in that way's node list
};

struct StreetGraph {
  std::vector<uint32_t> offsets;  // CSR: node i's incidences are [offsets[i], offsets[i+1])
  std::vector<StreetIncidence> incidences;  // all ways, including paths and tunnels
  // Carriageway segment ends meeting at each node: 1 dead end, 2 a road continuing,
  // >= 3 a junction. Counts only vehicle roads that are not tunnels.
  std::vector<uint8_t> road_degree;
  // Half width of the widest carriageway at each node (0 if none): a junction's radius.
  std::vector<float> road_half_width_m;

  std::span<const StreetIncidence> at(uint32_t node) const {
    return {incidences.data() + offsets[node], incidences.data() + offsets[node + 1]};
  }
  bool isJunction(uint32_t node) const { return road_degree[node] >= 3; }
};

// Ways referencing node indices >= node_count are ignored (the importer never produces them).
StreetGraph buildStreetGraph(const std::vector<StreetWay>& streets, std::size_t node_count);

}  // namespace polis
