// Coastline chains -> sea polygons inside a rectangle: pieces of chains inside it are closed
// along its border, walking counter-clockwise from where each piece enters to where the next
// one leaves, so that the sea (right of the coastline) ends up inside counter-clockwise rings.
#include "city/coastline.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <optional>
#include <unordered_map>

#include "city/ground_clip.hpp"

namespace polis {
namespace {

constexpr double kOnBorderM = 1e-6;

struct Chain {
  int64_t first_way = 0;
  std::vector<glm::dvec2> points;
  bool closed = false;
};

void append(std::vector<glm::dvec2>& to, const std::vector<glm::dvec2>& points) {
  for (const glm::dvec2& p : points) {
    if (to.empty() || to.back() != p) to.push_back(p);
  }
}

// Joins ways whose last node is another's first node. Branching data (two ways starting at one
// node) keeps the first; the rest start chains of their own.
std::vector<Chain> joinChains(const std::vector<CoastlineRecord>& coast) {
  std::unordered_map<int64_t, std::size_t> starting_at;
  std::unordered_map<int64_t, int> ending_at;
  for (std::size_t i = 0; i < coast.size(); ++i) {
    starting_at.emplace(coast[i].first_node, i);
    ++ending_at[coast[i].last_node];
  }
  std::vector<bool> used(coast.size(), false);
  std::vector<Chain> chains;
  auto follow = [&](std::size_t start) {
    Chain chain;
    chain.first_way = coast[start].osm_id;
    std::size_t at = start;
    while (!used[at]) {
      used[at] = true;
      append(chain.points, coast[at].points);
      if (coast[at].last_node == coast[start].first_node) {
        chain.closed = true;
        break;
      }
      const auto next = starting_at.find(coast[at].last_node);
      if (next == starting_at.end()) break;
      at = next->second;
    }
    if (chain.closed && chain.points.size() > 1 && chain.points.front() == chain.points.back())
      chain.points.pop_back();
    if (chain.points.size() >= 2) chains.push_back(std::move(chain));
  };
  // Chain starts first, so that open chains are followed from their beginning; then loops.
  for (std::size_t i = 0; i < coast.size(); ++i)
    if (!ending_at.contains(coast[i].first_node)) follow(i);
  for (std::size_t i = 0; i < coast.size(); ++i)
    if (!used[i]) follow(i);
  return chains;
}

// Position along the border, counter-clockwise from the lower left corner.
double borderPosition(const LocalBounds& b, glm::dvec2 p) {
  const double w = b.width(), h = b.height();
  const double d_bottom = std::abs(p.y - b.min.y), d_right = std::abs(p.x - b.max.x);
  const double d_top = std::abs(p.y - b.max.y), d_left = std::abs(p.x - b.min.x);
  const double nearest = std::min({d_bottom, d_right, d_top, d_left});
  if (nearest == d_bottom) return p.x - b.min.x;
  if (nearest == d_right) return w + (p.y - b.min.y);
  if (nearest == d_top) return w + h + (b.max.x - p.x);
  return 2 * w + h + (b.max.y - p.y);
}

bool onBorder(const LocalBounds& b, glm::dvec2 p) {
  return std::abs(p.x - b.min.x) < kOnBorderM || std::abs(p.x - b.max.x) < kOnBorderM ||
         std::abs(p.y - b.min.y) < kOnBorderM || std::abs(p.y - b.max.y) < kOnBorderM;
}

glm::dvec2 nearestBorderPoint(const LocalBounds& b, glm::dvec2 p) {
  const double d[4] = {p.y - b.min.y, b.max.x - p.x, b.max.y - p.y, p.x - b.min.x};
  const int side = static_cast<int>(std::min_element(d, d + 4) - d);
  if (side == 0) return {p.x, b.min.y};
  if (side == 1) return {b.max.x, p.y};
  if (side == 2) return {p.x, b.max.y};
  return {b.min.x, p.y};
}

// Liang-Barsky: the parameter range of segment a-b inside the rectangle.
std::optional<std::pair<double, double>> clipSegment(const LocalBounds& b, glm::dvec2 a,
                                                     glm::dvec2 c) {
  double t0 = 0, t1 = 1;
  const glm::dvec2 d = c - a;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x - b.min.x, b.max.x - a.x, a.y - b.min.y, b.max.y - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return std::nullopt;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
  }
  if (t0 > t1) return std::nullopt;
  return std::make_pair(t0, t1);
}

// The parts of an open chain inside the rectangle, each from the border (or the chain's start)
// to the border (or its end).
std::vector<std::vector<glm::dvec2>> insidePieces(const LocalBounds& b,
                                                  const std::vector<glm::dvec2>& pts) {
  std::vector<std::vector<glm::dvec2>> pieces;
  std::vector<glm::dvec2> current;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const auto range = clipSegment(b, pts[i], pts[i + 1]);
    if (!range || range->second - range->first <= 0) {
      if (current.size() >= 2) pieces.push_back(std::move(current));
      current.clear();
      continue;
    }
    const glm::dvec2 d = pts[i + 1] - pts[i];
    const glm::dvec2 in = pts[i] + d * range->first, out = pts[i] + d * range->second;
    if (current.empty() || range->first > 0) {
      if (current.size() >= 2) pieces.push_back(std::move(current));
      current = {in};
    }
    current.push_back(out);
    if (range->second < 1) {
      pieces.push_back(std::move(current));
      current.clear();
    }
  }
  if (current.size() >= 2) pieces.push_back(std::move(current));
  return pieces;
}

double signedArea(const std::vector<glm::dvec2>& ring) {
  double a = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const glm::dvec2 p = ring[i], q = ring[(i + 1) % ring.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;
}

// True when p lies to the right of the nearest coastline segment: on the sea side.
bool onSeaSide(const std::vector<Chain>& chains, glm::dvec2 p) {
  double best = std::numeric_limits<double>::infinity();
  bool sea = false;
  for (const Chain& chain : chains) {
    const std::size_t n = chain.points.size();
    for (std::size_t i = 0; i + 1 < n + (chain.closed ? 1 : 0); ++i) {
      const glm::dvec2 a = chain.points[i], c = chain.points[(i + 1) % n], d = c - a;
      const double len2 = glm::dot(d, d);
      if (len2 <= 0) continue;
      const double t = std::clamp(glm::dot(p - a, d) / len2, 0.0, 1.0);
      const double dist = glm::length(p - (a + d * t));
      // Ties at a shared vertex: the segment the point is more clearly beside decides.
      const double side = d.x * (p.y - a.y) - d.y * (p.x - a.x);
      if (dist < best - 1e-9 || (dist < best + 1e-9 && std::abs(side) > 0)) {
        best = dist;
        sea = side < 0;
      }
    }
  }
  return sea;
}

clip::Path toPath(const std::vector<glm::dvec2>& ring) {
  clip::Path path;
  path.reserve(ring.size());
  for (const glm::dvec2& p : ring) path.push_back(clip::toInt(p));
  return path;
}

}  // namespace

SeaResult seaPolygons(const std::vector<CoastlineRecord>& coastlines, const LocalBounds& extent,
                      Diagnostics& diagnostics) {
  SeaResult result;
  if (coastlines.empty() || !extent.valid()) return result;
  const std::vector<Chain> chains = joinChains(coastlines);
  result.chains = chains.size();

  struct Piece {
    std::vector<glm::dvec2> points;
    int64_t way;
    double entry, exit;  // border positions of the first and last point
    bool used = false;
  };
  std::vector<Piece> pieces;
  clip::Paths sea, islands;
  for (const Chain& chain : chains) {
    const std::string where = "way " + std::to_string(chain.first_way);
    if (chain.closed) {
      if (chain.points.size() < 3) continue;
      // Clockwise rings are sea enclosed by land; counter-clockwise ones islands.
      (signedArea(chain.points) > 0 ? islands : sea).push_back(toPath(chain.points));
      continue;
    }
    ++result.open_chains;
    for (auto& points : insidePieces(extent, chain.points)) {
      for (const bool front : {true, false}) {
        const glm::dvec2 end = front ? points.front() : points.back();
        if (onBorder(extent, end)) continue;
        diagnostics.warn("coastline", where,
                         "coastline ends inside the scene; extended straight to its edge");
        const glm::dvec2 edge = nearestBorderPoint(extent, end);
        if (front) {
          points.insert(points.begin(), edge);
        } else {
          points.push_back(edge);
        }
      }
      const double entry = borderPosition(extent, points.front());
      const double exit = borderPosition(extent, points.back());
      pieces.push_back({std::move(points), chain.first_way, entry, exit});
    }
  }

  const double perimeter = 2 * (extent.width() + extent.height());
  const glm::dvec2 corners[4] = {extent.min, {extent.max.x, extent.min.y}, extent.max,
                                 {extent.min.x, extent.max.y}};
  const double corner_at[4] = {0, extent.width(), extent.width() + extent.height(),
                               2 * extent.width() + extent.height()};
  for (std::size_t start = 0; start < pieces.size(); ++start) {
    if (pieces[start].used) continue;
    std::vector<glm::dvec2> ring;
    std::size_t at = start;
    bool closed = false;
    for (std::size_t steps = 0; steps <= pieces.size(); ++steps) {
      Piece& piece = pieces[at];
      piece.used = true;
      // The coastline against its direction, sea on the left: exit back to entry.
      for (auto it = piece.points.rbegin(); it != piece.points.rend(); ++it) ring.push_back(*it);
      // Along the border counter-clockwise to the nearest exit of any piece.
      std::size_t next = pieces.size();
      double best = perimeter * 2;
      for (std::size_t j = 0; j < pieces.size(); ++j) {
        double d = pieces[j].exit - piece.entry;
        if (d < 0) d += perimeter;
        if (d == 0 && j == at) d = perimeter;  // leaves where it entered: the whole border
        if (d < best) best = d, next = j;
      }
      std::vector<std::pair<double, glm::dvec2>> passed;  // corners on the way, in order
      for (int k = 0; k < 4; ++k) {
        double rel = corner_at[k] - piece.entry;
        if (rel <= 0) rel += perimeter;
        if (rel < best) passed.emplace_back(rel, corners[k]);
      }
      std::sort(passed.begin(), passed.end(),
                [](const auto& x, const auto& y) { return x.first < y.first; });
      for (const auto& [rel, corner] : passed) ring.push_back(corner);
      if (next == start) {
        closed = true;
        break;
      }
      if (pieces[next].used) break;
      at = next;
    }
    if (!closed || ring.size() < 3) {
      diagnostics.warn("coastline", "way " + std::to_string(pieces[start].way),
                       "coastline pieces do not close into a sea area; left out");
      continue;
    }
    if (signedArea(ring) <= 0) {
      diagnostics.warn("coastline", "way " + std::to_string(pieces[start].way),
                       "coastline runs with the land on its right here; left out");
      continue;
    }
    sea.push_back(toPath(ring));
  }
  if (pieces.empty() && onSeaSide(chains, 0.5 * (extent.min + extent.max))) {
    sea.push_back(toPath({corners[0], corners[1], corners[2], corners[3]}));
  }
  if (sea.empty()) return result;
  clip::Box box;
  box.add(clip::Paths{toPath({corners[0], corners[1], corners[2], corners[3]})});
  const clip::Region cut = clip::subtractRegion(sea, islands);
  result.polygons = clip::clipToRectRegion(cut.paths, box).polygons;
  return result;
}

}  // namespace polis
