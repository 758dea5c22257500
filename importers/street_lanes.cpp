#include "importers/street_lanes.hpp"

#include <algorithm>

namespace polis {

LaneLayout layoutOf(const StreetWay& way) {
  LaneLayout l;
  l.forward = way.lanes_forward;
  l.backward = way.lanes_backward;
  l.shared = way.lanes <= 1 && l.forward > 0 && l.backward > 0;
  l.half = way.width_m * 0.5;
  const int count = l.shared ? 1 : std::max(1, l.forward + l.backward);
  l.lane = way.width_m / count;
  if (l.shared) l.forward = l.backward = 0;
  return l;
}

std::optional<double> laneCentreLateral(const StreetWay& way, bool against_way, int index) {
  if (!isVehicleRoad(way.road_class) || index < 0) return std::nullopt;
  const LaneLayout l = layoutOf(way);
  if (l.shared) {
    if (index > 0) return std::nullopt;
    return against_way ? l.half * 0.5 : -l.half * 0.5;
  }
  if (against_way) {
    if (index >= l.backward) return std::nullopt;
    return l.half - (index + 0.5) * l.lane;
  }
  if (index >= l.forward) return std::nullopt;
  return -l.half + (index + 0.5) * l.lane;
}

}  // namespace polis
