#include "importers/footprint_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <vector>

namespace polis {
namespace {

double distanceToSegment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 ab = b - a;
  const double length2 = glm::dot(ab, ab);
  const double t = length2 > 0 ? std::clamp(glm::dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

// x coordinates where the horizontal line at `y` crosses the ring's edges (half-open rule, so a
// vertex exactly on the line is counted once).
void scanlineCrossings(const Ring& ring, double y, std::vector<double>& xs) {
  const std::size_t n = ring.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const glm::dvec2 a = ring[j], b = ring[i];
    if ((a.y > y) != (b.y > y)) xs.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
  }
}

}  // namespace

double signedArea(const Ring& ring) {
  const std::size_t n = ring.size();
  if (n < 3) return 0;
  double twice = 0;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    twice += (ring[j].x - ring[i].x) * (ring[j].y + ring[i].y);
  }
  return 0.5 * twice;
}

bool pointInRing(const Ring& ring, glm::dvec2 p) {
  const std::size_t n = ring.size();
  if (n < 3) return false;
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const glm::dvec2 a = ring[j], b = ring[i];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) {
      inside = !inside;
    }
  }
  return inside;
}

double distanceToRing(const Ring& ring, glm::dvec2 p) {
  double nearest = std::numeric_limits<double>::infinity();
  const std::size_t n = ring.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    nearest = std::min(nearest, distanceToSegment(p, ring[j], ring[i]));
  }
  return nearest;
}

bool pointInPolygon(const Polygon& polygon, glm::dvec2 p, double tolerance_m) {
  if (!pointInRing(polygon.outer, p) && distanceToRing(polygon.outer, p) > tolerance_m) {
    return false;
  }
  for (const Ring& hole : polygon.holes) {
    if (pointInRing(hole, p) && distanceToRing(hole, p) > tolerance_m) return false;
  }
  return true;
}

std::optional<glm::dvec2> interiorPoint(const Polygon& polygon) {
  if (polygon.outer.size() < 3) return std::nullopt;
  double min_y = std::numeric_limits<double>::infinity();
  double max_y = -min_y;
  for (const auto& p : polygon.outer) {
    min_y = std::min(min_y, p.y);
    max_y = std::max(max_y, p.y);
  }
  if (!(max_y > min_y)) return std::nullopt;

  // Off-centre fractions so a scanline rarely runs exactly along a horizontal edge.
  constexpr std::array kScanFractions = {0.5013, 0.2507, 0.7509, 0.1253, 0.8761, 0.3761, 0.6263};
  // Candidates are the midpoints of the interior spans; the one farthest from every edge wins,
  // so a wide but shallow span (the base of a U) does not beat a narrow deep one.
  std::optional<glm::dvec2> best;
  double best_clearance = 0;
  std::vector<double> xs;
  for (double fraction : kScanFractions) {
    const double y = min_y + fraction * (max_y - min_y);
    xs.clear();
    scanlineCrossings(polygon.outer, y, xs);
    for (const Ring& hole : polygon.holes) scanlineCrossings(hole, y, xs);
    std::sort(xs.begin(), xs.end());
    // Even-odd: spans [x0,x1], [x2,x3], ... are inside.
    for (std::size_t i = 0; i + 1 < xs.size(); i += 2) {
      if (!(xs[i + 1] > xs[i])) continue;
      const glm::dvec2 candidate(0.5 * (xs[i] + xs[i + 1]), y);
      double clearance = distanceToRing(polygon.outer, candidate);
      for (const Ring& hole : polygon.holes) {
        clearance = std::min(clearance, distanceToRing(hole, candidate));
      }
      if (clearance > best_clearance) {
        best_clearance = clearance;
        best = candidate;
      }
    }
  }
  return best;
}

}  // namespace polis
