#pragma once
// Where a carriageway's lanes lie across it, as the ground layers paint them (dividers,
// arrows) and as the traffic simulation is checked against: a way's width split evenly among
// its lanes, backward lanes on the left of the way's direction, forward lanes on the right
// (right-hand traffic).
#include <optional>

#include "importers/street_record.hpp"

namespace polis {

// Lateral positions are metres left of the way's centreline (negative: right).
struct LaneLayout {
  int forward = 0, backward = 0;
  bool shared = false;  // one lane used by both directions
  double half = 0, lane = 0;
  double divider() const { return half - backward * lane; }
};
LaneLayout layoutOf(const StreetWay& way);

// The centreline of the `index`-th lane (0: rightmost as seen by its traffic) of one travel
// direction (`against_way`: opposite to the way's node order). On a shared lane each direction
// keeps to the middle of its right half. nullopt when the way has no such lane.
std::optional<double> laneCentreLateral(const StreetWay& way, bool against_way, int index);

}  // namespace polis
