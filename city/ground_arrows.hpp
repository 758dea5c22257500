#pragma once
// Turn arrows painted in the lanes of a carriageway before a junction, from OSM turn:lanes
// (importers: StreetWay::turn_lanes_forward / _backward, left to right in travel direction).
// Shapes follow the German RMS in town, simplified: a 5 m arrow, 0.24 m shaft, heads 0.9 m.
#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <string_view>
#include <vector>

namespace polis {

// One bit per arrow head; a lane value "left;through" sets two.
enum TurnArrowBits : uint16_t {
  kTurnThrough = 1u << 0,
  kTurnLeft = 1u << 1,
  kTurnRight = 1u << 2,
  kTurnSlightLeft = 1u << 3,
  kTurnSlightRight = 1u << 4,
  kTurnSharpLeft = 1u << 5,
  kTurnSharpRight = 1u << 6,
  kTurnMergeToLeft = 1u << 7,
  kTurnMergeToRight = 1u << 8,
  kTurnReverse = 1u << 9,
};

struct TurnLaneValue {
  uint16_t arrows = 0;   // TurnArrowBits; 0 for "", "none" or only unknown parts
  bool unknown = false;  // some ';'-separated part is no turn:lanes value
};

// One lane of a turn:lanes value, e.g. "through;slight_right" (case and blanks ignored).
TurnLaneValue parseTurnLane(std::string_view value);

inline constexpr double kArrowLengthM = 5.0;

// A painted arrow. `base` and `tip` lie on the lane's centre line, the arrow points from the
// base to the tip along the travel direction (local metres).
struct LaneArrow {
  uint32_t way = 0;      // index into OsmImportResult::streets
  bool forward = true;   // travel along the way's node order
  int lane = 0;          // 0 = leftmost lane in travel direction
  uint16_t arrows = 0;   // TurnArrowBits
  glm::dvec2 base{0};
  glm::dvec2 tip{0};
  glm::dvec2 direction{1, 0};  // unit, travel direction at the arrow
};

// The arrow's surface as counter-clockwise triangles in the arrow frame: u metres along the
// travel direction from the base (0 .. kArrowLengthM), v metres to the left of it.
// Empty for arrows == 0. The result is cached per combination and stays valid.
const std::vector<std::array<glm::dvec2, 3>>& arrowTriangles(uint16_t arrows);

}  // namespace polis
