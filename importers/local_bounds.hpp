#pragma once
// An axis-aligned rectangle in the scene's local ENU frame (metres, x east, y north): a scene's
// extent, the area a DEM is read for, the area a terrain mesh covers.
#include <algorithm>
#include <glm/vec2.hpp>

namespace polis {

struct LocalBounds {
  glm::dvec2 min{0.0};
  glm::dvec2 max{0.0};

  // False for an empty or inverted rectangle (also for NaN corners).
  bool valid() const { return max.x > min.x && max.y > min.y; }
  double width() const { return max.x - min.x; }
  double height() const { return max.y - min.y; }
  bool contains(glm::dvec2 p) const {
    return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y;
  }
  LocalBounds expanded(double margin_m) const {
    return {min - glm::dvec2(margin_m), max + glm::dvec2(margin_m)};
  }
  glm::dvec2 clamp(glm::dvec2 p) const {
    return {std::clamp(p.x, min.x, max.x), std::clamp(p.y, min.y, max.y)};
  }
};

}  // namespace polis
