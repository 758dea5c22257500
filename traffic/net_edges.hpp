#pragma once
// The lanes of a SUMO network's normal edges as netconvert built them from OSM: which OSM
// ways an edge came from (--output.original-names' origId), which of its lanes are the carriageway's,
// their widths and shapes. For checking the network against the streets the city renders.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/vec2.hpp>

namespace polis {

struct NetLane {
  std::string id;
  bool road = true;  // a carriageway's lane: cars or buses may use it (not a sidewalk or bike lane)
  double width_m = 3.2;
  std::vector<glm::dvec2> shape;  // net coordinates
  std::vector<double> shape_z;    // the shape's heights, when the network has elevation
};

struct NetEdge {
  std::string id;
  std::vector<int64_t> osm_ways;  // origId; several when netconvert joined ways
  bool against_way = false;       // a leading '-': travels against the way's node order
  std::string spread = "right";   // spreadType: where the lanes lie about the edge's shape
  std::vector<NetLane> lanes;     // SUMO's order: index 0 rightmost
  int roadLanes() const;
  // The index of lane `lane_index` among the road lanes, counted from the right.
  std::optional<int> roadLaneIndex(int lane_index) const;
};

struct NetEdges {
  std::unordered_map<std::string, NetEdge> edges;  // normal edges only (no ':' internal ones)
  std::size_t joined_junctions = 0;                // junctions netconvert joined from several OSM nodes
};

// nullopt with `error` (file, line:column, what) when the file is not a readable network.
std::optional<NetEdges> readNetEdges(const std::filesystem::path& net_file, std::string& error);

}  // namespace polis
