#include "city/footprint.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <limits>

// Exact predicates only: validity decides whether the straight skeleton may run, and it must
// never see a ring that merely looks simple in floating point.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace polis::footprint {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using Segment = Kernel::Segment_2;

// OSM nodes closer than this are one node drawn twice; 1 mm is far below mapping accuracy.
constexpr double kDuplicateM = 1e-3;
// A vertex this close to the chord of its neighbours adds no shape, only a wall seam.
constexpr double kCollinearM = 2e-3;
// Folds back sharper than ~0.06 degrees are digitising slips (spikes), not corners.
constexpr double kSpikeSin = 1e-3;
constexpr double kMinAreaM2 = 1e-3;
// Below this many edges a quadratic pair test beats building a grid.
constexpr std::size_t kGridThreshold = 64;

double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

bool finite(glm::dvec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// Removes vertex `b` between `a` and `c` when it is redundant or a spike.
bool isRedundant(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  const glm::dvec2 ab = a - b;
  const glm::dvec2 cb = c - b;
  const double lab = glm::length(ab);
  const double lcb = glm::length(cb);
  if (lab < kDuplicateM || lcb < kDuplicateM) return true;
  const double s = cross(ab, cb);
  if (glm::dot(ab, cb) > 0) return std::abs(s) <= kSpikeSin * lab * lcb;  // folds back
  const double lac = glm::length(c - a);
  return lac > 0 && std::abs(s) / lac <= kCollinearM;  // distance of b from chord ac
}

struct Edge {
  Point a;
  Point b;
  uint32_t ring;
  uint32_t index;  // start vertex within the ring
  uint32_t ring_size;
  double min_x, min_y, max_x, max_y;
};

bool adjacent(const Edge& e, const Edge& f) {
  if (e.ring != f.ring) return false;
  const uint32_t n = e.ring_size;
  return (e.index + 1) % n == f.index || (f.index + 1) % n == e.index;
}

bool edgesConflict(const Edge& e, const Edge& f) {
  if (e.max_x < f.min_x || f.max_x < e.min_x || e.max_y < f.min_y || f.max_y < e.min_y) {
    return false;
  }
  if (adjacent(e, f)) {
    if (e.ring_size == 2) return true;
    // Adjacent edges share one vertex; they conflict only when they overlap along a line.
    const bool e_first = (e.index + 1) % e.ring_size == f.index;
    const Point& shared = e_first ? e.b : e.a;
    const Point& p = e_first ? e.a : e.b;
    const Point& q = e_first ? f.b : f.a;
    if (CGAL::orientation(p, shared, q) != CGAL::COLLINEAR) return false;
    return CGAL::collinear_are_ordered_along_line(p, q, shared) ||
           CGAL::collinear_are_ordered_along_line(q, p, shared);
  }
  return CGAL::do_intersect(Segment(e.a, e.b), Segment(f.a, f.b));
}

std::vector<Edge> collectEdges(const std::vector<const Ring*>& rings) {
  std::vector<Edge> edges;
  for (uint32_t r = 0; r < rings.size(); ++r) {
    const Ring& ring = *rings[r];
    const auto n = static_cast<uint32_t>(ring.size());
    for (uint32_t i = 0; i < n; ++i) {
      const glm::dvec2 a = ring[i];
      const glm::dvec2 b = ring[(i + 1) % n];
      edges.push_back({Point(a.x, a.y), Point(b.x, b.y), r, i, n, std::min(a.x, b.x),
                       std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)});
    }
  }
  return edges;
}

}  // namespace

double signedArea2(const Ring& ring) {
  double sum = 0;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) sum += cross(ring[i], ring[(i + 1) % n]);
  return sum;
}

double area(const Polygon& polygon) {
  double a = std::abs(signedArea2(polygon.outer));
  for (const Ring& hole : polygon.holes) a -= std::abs(signedArea2(hole));
  return 0.5 * a;
}

glm::dvec2 areaCentroid(const Ring& ring) {
  if (ring.empty()) return glm::dvec2(0);
  // Relative to the first vertex so far-from-origin rings keep their precision.
  const glm::dvec2 o = ring[0];
  double a2 = 0;
  glm::dvec2 c(0);
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const glm::dvec2 p = ring[i] - o;
    const glm::dvec2 q = ring[(i + 1) % ring.size()] - o;
    const double w = cross(p, q);
    a2 += w;
    c += (p + q) * w;
  }
  if (std::abs(a2) < 1e-12) {
    glm::dvec2 mean(0);
    for (const auto& p : ring) mean += p - o;
    return o + mean / static_cast<double>(ring.size());
  }
  return o + c / (3.0 * a2);
}

bool cleanRing(Ring& ring) {
  ring.erase(std::remove_if(ring.begin(), ring.end(), [](glm::dvec2 p) { return !finite(p); }),
             ring.end());
  // Repeat until stable: removing one vertex can make its neighbour redundant.
  bool changed = true;
  while (changed && ring.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < ring.size() && ring.size() >= 3;) {
      const std::size_t n = ring.size();
      const glm::dvec2 a = ring[(i + n - 1) % n];
      const glm::dvec2 c = ring[(i + 1) % n];
      if (isRedundant(a, ring[i], c)) {
        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
      } else {
        ++i;
      }
    }
  }
  return ring.size() >= 3 && std::abs(signedArea2(ring)) * 0.5 >= kMinAreaM2;
}

bool ringsAreSimple(const std::vector<const Ring*>& rings) {
  const std::vector<Edge> edges = collectEdges(rings);
  const std::size_t n = edges.size();
  if (n <= kGridThreshold) {
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        if (edgesConflict(edges[i], edges[j])) return false;
      }
    }
    return true;
  }
  double min_x = std::numeric_limits<double>::max(), min_y = min_x;
  double max_x = -min_x, max_y = -min_x;
  for (const Edge& e : edges) {
    min_x = std::min(min_x, e.min_x);
    min_y = std::min(min_y, e.min_y);
    max_x = std::max(max_x, e.max_x);
    max_y = std::max(max_y, e.max_y);
  }
  const int cells = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(n))));
  const double cw = std::max((max_x - min_x) / cells, 1e-9);
  const double ch = std::max((max_y - min_y) / cells, 1e-9);
  auto cellX = [&](double x) {
    return std::clamp(static_cast<int>((x - min_x) / cw), 0, cells - 1);
  };
  auto cellY = [&](double y) {
    return std::clamp(static_cast<int>((y - min_y) / ch), 0, cells - 1);
  };
  std::vector<std::vector<uint32_t>> grid(static_cast<std::size_t>(cells) * cells);
  for (uint32_t i = 0; i < n; ++i) {
    const Edge& e = edges[i];
    for (int y = cellY(e.min_y); y <= cellY(e.max_y); ++y) {
      for (int x = cellX(e.min_x); x <= cellX(e.max_x); ++x) {
        grid[static_cast<std::size_t>(y) * cells + x].push_back(i);
      }
    }
  }
  for (int y = 0; y < cells; ++y) {
    for (int x = 0; x < cells; ++x) {
      const auto& cell = grid[static_cast<std::size_t>(y) * cells + x];
      for (std::size_t a = 0; a < cell.size(); ++a) {
        for (std::size_t b = a + 1; b < cell.size(); ++b) {
          const Edge& e = edges[cell[a]];
          const Edge& f = edges[cell[b]];
          // Test each pair once: in the cell holding the corner where their boxes overlap.
          if (cellX(std::max(e.min_x, f.min_x)) != x || cellY(std::max(e.min_y, f.min_y)) != y) {
            continue;
          }
          if (edgesConflict(e, f)) return false;
        }
      }
    }
  }
  return true;
}

bool pointInRing(const Ring& ring, glm::dvec2 p) {
  bool inside = false;
  const std::size_t n = ring.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const glm::dvec2 a = ring[i];
    const glm::dvec2 b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) {
      inside = !inside;
    }
  }
  return inside;
}

bool repairPolygon(Polygon& polygon, std::vector<std::string>& problems) {
  if (!cleanRing(polygon.outer)) {
    problems.push_back("outer ring has fewer than 3 distinct vertices or no area");
    return false;
  }
  if (signedArea2(polygon.outer) < 0) std::reverse(polygon.outer.begin(), polygon.outer.end());
  if (!ringsAreSimple({&polygon.outer})) {
    problems.push_back("outer ring intersects itself");
    return false;
  }
  std::vector<Ring> kept;
  for (Ring& hole : polygon.holes) {
    if (!cleanRing(hole)) {
      problems.push_back("dropped a degenerate inner ring");
      continue;
    }
    if (signedArea2(hole) > 0) std::reverse(hole.begin(), hole.end());
    if (!pointInRing(polygon.outer, hole[0])) {
      problems.push_back("dropped an inner ring outside the outer ring");
      continue;
    }
    bool nested = false;
    for (const Ring& other : kept) {
      nested = nested || pointInRing(other, hole[0]) || pointInRing(hole, other[0]);
    }
    std::vector<const Ring*> rings{&polygon.outer};
    for (const Ring& other : kept) rings.push_back(&other);
    rings.push_back(&hole);
    if (nested || !ringsAreSimple(rings)) {
      problems.push_back("dropped an inner ring that crosses or touches another ring");
      continue;
    }
    kept.push_back(std::move(hole));
  }
  polygon.holes = std::move(kept);
  return true;
}

std::vector<glm::dvec2> convexHull(std::vector<glm::dvec2> points) {
  std::sort(points.begin(), points.end(),
            [](glm::dvec2 a, glm::dvec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<glm::dvec2> hull(2 * points.size());
  std::size_t k = 0;
  // Andrew's monotone chain: lower hull, then upper hull.
  for (const auto& p : points) {
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, t = k + 1; i-- > 0;) {
    const glm::dvec2 p = points[i];
    while (k >= t && cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0) --k;
    hull[k++] = p;
  }
  hull.resize(k - 1);
  return hull;
}

OrientedBox orientedBox(const Ring& ring) {
  OrientedBox best;
  if (ring.empty()) return best;
  const glm::dvec2 o = ring[0];
  std::vector<glm::dvec2> local;
  local.reserve(ring.size());
  for (const auto& p : ring) local.push_back(p - o);
  const std::vector<glm::dvec2> hull = convexHull(local);
  double best_area = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const glm::dvec2 e = hull[(i + 1) % hull.size()] - hull[i];
    const double len = glm::length(e);
    if (len < 1e-9) continue;
    const glm::dvec2 u = e / len;
    const glm::dvec2 v(-u.y, u.x);
    double u0 = std::numeric_limits<double>::max(), u1 = -u0, v0 = u0, v1 = -u0;
    for (const auto& p : hull) {
      u0 = std::min(u0, glm::dot(p, u));
      u1 = std::max(u1, glm::dot(p, u));
      v0 = std::min(v0, glm::dot(p, v));
      v1 = std::max(v1, glm::dot(p, v));
    }
    const double a = (u1 - u0) * (v1 - v0);
    // Ties (squares, symmetric shapes) keep the first candidate so results are deterministic.
    if (a < best_area * (1 - 1e-9)) {
      best_area = a;
      best.centre = o + u * (0.5 * (u0 + u1)) + v * (0.5 * (v0 + v1));
      const bool u_longer = (u1 - u0) >= (v1 - v0);
      best.long_axis = u_longer ? u : v;
      best.long_m = u_longer ? u1 - u0 : v1 - v0;
      best.short_m = u_longer ? v1 - v0 : u1 - u0;
    }
  }
  if (best_area == std::numeric_limits<double>::max()) best.centre = o;
  best.short_axis = glm::dvec2(-best.long_axis.y, best.long_axis.x);
  return best;
}

bool isStarShapedAbout(const Ring& ring, glm::dvec2 centre) {
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec2 a = ring[i];
    const glm::dvec2 b = ring[(i + 1) % n];
    const double len = glm::length(b - a);
    // Require a margin so fan triangles never come out as slivers with flipped normals.
    if (cross(b - a, centre - a) <= 1e-6 * len * len + 1e-9) return false;
  }
  return true;
}

}  // namespace polis::footprint
