#pragma once
// The street graph as typed records in the scene's local east-north-up frame (metres, double):
// OSM highway ways become StreetWays (edges) over StreetNodes (every node a street way uses,
// shared nodes are junctions). Produced by the OSM importer; consumed by city/ground_layers
// (surfaces, markings) and later by the traffic simulation. Tags are already parsed and
// defaulted by the rules in importers/street_tags.hpp.
#include <cstdint>
#include <glm/vec2.hpp>
#include <optional>
#include <string>
#include <vector>

namespace polis {

// highway=* values that carry a way; *_link values map to their class with StreetWay::link.
enum class RoadClass : uint8_t {
  Motorway,
  Trunk,
  Primary,
  Secondary,
  Tertiary,
  Unclassified,
  Residential,
  LivingStreet,
  Service,
  Track,
  Busway,
  Road,        // highway=road: class unknown to the mapper
  Pedestrian,  // pedestrian street (a linear way; pedestrian areas are AreaRecords)
  Footway,
  Cycleway,
  Path,
  Steps,
  Bridleway,
};

// True for classes drawn as carriageways (road surface, markings); the rest are paths.
constexpr bool isVehicleRoad(RoadClass c) { return c <= RoadClass::Road; }

// Travel direction relative to the way's node order.
enum class Oneway : uint8_t { No, Forward, Backward };

// Which side of the way (seen along its node order) has something; bit 0 left, bit 1 right.
enum class Sides : uint8_t { None = 0, Left = 1, Right = 2, Both = 3 };
constexpr bool hasLeft(Sides s) { return (static_cast<uint8_t>(s) & 1) != 0; }
constexpr bool hasRight(Sides s) { return (static_cast<uint8_t>(s) & 2) != 0; }

enum class CrossingKind : uint8_t {
  None,
  Zebra,           // crossing=zebra / marked / uncontrolled, crossing_ref=zebra, or untagged
  TrafficSignals,  // crossing=traffic_signals: marked by two broken lines, no zebra
  Unmarked,        // crossing=unmarked / no: nothing painted
};

// lit=* on a way: Unknown when untagged (street lights then go by the road class).
enum class Lit : uint8_t { Unknown, Yes, No };

// traffic_signals:direction (or direction on highway=stop), relative to the way's node order
// of the way the node lies on.
enum class NodeDirection : uint8_t { Both, Forward, Backward };

struct StreetNode {
  int64_t osm_id = 0;
  glm::dvec2 position{0};                      // local metres
  bool traffic_signals = false;                // highway=traffic_signals
  bool stop = false;                           // highway=stop
  bool give_way = false;                       // highway=give_way
  CrossingKind crossing = CrossingKind::None;  // highway=crossing (or crossing=* on the node)
  NodeDirection signal_direction = NodeDirection::Both;
  uint16_t way_count = 0;  // street ways that use this node; >= 2 where ways meet
};

struct StreetWay {
  int64_t osm_id = 0;
  std::vector<uint32_t> nodes;  // indices into OsmImportResult::street_nodes, >= 2, no repeats
                                // of the same node back to back
  std::string highway;          // raw highway=* value, e.g. "primary_link"
  RoadClass road_class = RoadClass::Road;
  bool link = false;        // *_link
  bool roundabout = false;  // junction=roundabout / circular

  Oneway oneway = Oneway::No;  // explicit, or implied on motorways and roundabouts
  // Lanes: explicit, from lanes:forward/backward or turn:lanes, else defaults by class and
  // oneway. A two-way road with a single shared lane has lanes = 1 and both directions 1.
  // Paths have no lanes (0, 0, 0).
  int lanes = 0;
  int lanes_forward = 0;
  int lanes_backward = 0;
  std::vector<std::string> turn_lanes_forward;  // per lane, left to right: "left", "through;right"
  std::vector<std::string> turn_lanes_backward;

  double width_m = 0;                  // carriageway (paths: tread) width, always > 0
  bool width_tagged = false;           // from width=*, not from lanes x lane width
  std::optional<double> maxspeed_kmh;  // +infinity for "none" (no limit)

  Sides sidewalk = Sides::None;  // sidewalk=* / sidewalk:left|right|both=*; "separate" is None
  double sidewalk_width_m = 2.0;
  Sides cycleway_lane = Sides::None;   // cycleway=lane: painted lane inside the carriageway
  Sides cycleway_track = Sides::None;  // cycleway=track: separate strip beside the road

  std::string name;
  std::string surface;  // lower-case surface=* value; empty when untagged

  bool bridge = false;    // bridge=* (not "no")
  bool tunnel = false;    // tunnel=* other than "no" and "building_passage" (that one stays
                          // at ground level, under the building)
  int layer = 0;          // layer=*; a bridge without a layer counts as layer 1
  bool crossing = false;  // footway=crossing / cycleway=crossing / path=crossing
  CrossingKind crossing_kind = CrossingKind::None;  // crossing=* on a crossing way
  Lit lit = Lit::Unknown;  // lit=yes/24/7/automatic/limited/sunset-sunrise: Yes; lit=no: No
};

}  // namespace polis
