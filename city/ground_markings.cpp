// Road markings (German rules, simplified): centre lines, lane dividers, edge lines and cycle
// lane lines along carriageways, zebra crossings and signal crossings, and stop lines.
#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <optional>
#include <unordered_map>

#include "city/ground_builder.hpp"

namespace polis {
namespace {

// Line widths and dash patterns after the German RMS: narrow lines 0.12 m in town and 0.15 m
// on motorways, broad lines (cycle lanes) 0.25 m; guide lines 3 m dash / 6 m gap in town,
// 6 / 12 m on motorways and trunk roads.
constexpr double kNarrowLineM = 0.12;
constexpr double kMotorwayLineM = 0.15;
constexpr double kBroadLineM = 0.25;
constexpr double kEdgeInsetM = 0.25;
constexpr double kCycleLaneWidthM = 1.5;
constexpr double kZebraHalfLengthM = 1.5;  // along the road: a 3 m wide crossing
constexpr double kZebraBarM = 0.5;
constexpr double kZebraGapM = 0.5;
constexpr double kFurtOffsetM = 2.0;  // signal crossings: two broken lines 4 m apart
constexpr double kFurtDashM = 0.5;
constexpr double kFurtGapM = 0.25;
constexpr double kStopLineHalfM = 0.25;  // a 0.5 m broad stop line
constexpr double kStopDistanceM = 3.0;   // before the signal node
constexpr double kJunctionClearM = 1.0;  // markings stop this far outside a junction
constexpr double kCrossingClearM = 0.5;  // ... and this far from a crossing
constexpr double kCrossingMergeM = 4.0;  // crossings closer than this on one road are one
constexpr double kGridCellM = 32.0;
constexpr double kMinMarkedRunM = 2.5;      // spatial hash for crossing ways without shared nodes

struct Crossing {
  uint32_t way;
  double s;
  CrossingKind kind;
};

struct Interval {
  double a, b;
};

bool marked(RoadClass c) { return c <= RoadClass::Residential; }

class MarkingPainter {
 public:
  explicit MarkingPainter(GroundContext& ctx) : m_ctx(ctx) {}

  void run() {
    collectCrossings();
    for (uint32_t w = 0; w < m_ctx.osm.streets.size(); ++w) {
      if (m_ctx.drawn(w) && isVehicleRoad(m_ctx.osm.streets[w].road_class)) lines(w);
    }
    for (const Crossing& c : m_crossings) paintCrossing(c);
    stopLines();
    addLaneArrows(m_ctx, m_crossings_by_way, m_ctx.lane_arrows);
  }

 private:
  double pieceLength(uint32_t w) const {
    if (m_ctx.decks[w].raised) return 2.0;
    return m_ctx.builder.draped() ? m_ctx.options.drape_cell_m : 1e9;
  }

  glm::dvec3 lift(uint32_t w, glm::dvec2 p, double s) const {
    return {p.x, p.y, m_ctx.surfaceZ(w, p, s) + kMarkingLayerZ};
  }

  // A rectangle centred on the road at arc length s: [t0, t1] along the tangent there,
  // [l0, l1] across (left positive).
  void box(uint32_t w, double s, double t0, double t1, double l0, double l1) {
    const Polyline& line = m_ctx.lines[w];
    const glm::dvec2 p = pointAt(line, s), t = tangentAt(line, s), n = leftOf(t);
    auto at = [&](double u, double v) { return lift(w, p + t * u + n * v, s + u); };
    m_ctx.builder.addQuad(GroundLayer::Markings, GroundMaterial::MarkingWhite,
                          {at(t0, l0), at(t1, l0), at(t1, l1), at(t0, l1)});
  }

  // A stripe of `width` along the road from s0 to s1 at lateral offset `lateral`.
  void stripe(uint32_t w, double s0, double s1, double lateral, double width) {
    std::vector<double> ss;
    const auto pts = offsetSection(m_ctx.lines[w], s0, s1, lateral, &ss);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const glm::dvec2 d = pts[i + 1] - pts[i];
      const double len = glm::length(d);
      if (len < 1e-3) continue;
      const glm::dvec2 n = leftOf(d / len) * (width * 0.5);
      m_ctx.builder.addQuad(GroundLayer::Markings, GroundMaterial::MarkingWhite,
                            {lift(w, pts[i] - n, ss[i]), lift(w, pts[i + 1] - n, ss[i + 1]),
                             lift(w, pts[i + 1] + n, ss[i + 1]), lift(w, pts[i] + n, ss[i])});
    }
  }

  void line(uint32_t w, const std::vector<Interval>& allowed, double lateral, double width,
            double dash, double gap) {
    for (const Interval& iv : allowed) {
      if (dash <= 0) {
        const auto cuts = splitRange(iv.a, iv.b, pieceLength(w));
        for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
          stripe(w, cuts[i], cuts[i + 1], lateral, width);
        }
        continue;
      }
      for (double s = iv.a; s < iv.b; s += dash + gap) {
        const double e = std::min(s + dash, iv.b);
        if (e - s > 0.3 * dash) stripe(w, s, e, lateral, width);
      }
    }
  }

  // [0, length] minus the junction and crossing zones of way w.
  std::vector<Interval> allowedIntervals(uint32_t w) const {
    const StreetWay& way = m_ctx.osm.streets[w];
    const double length = m_ctx.lines[w].length();
    std::vector<Interval> blocked;
    for (std::size_t i = 0; i < way.nodes.size(); ++i) {
      const uint32_t n = way.nodes[i];
      const double s = m_ctx.node_s[w][i];
      if (m_ctx.graph.isJunction(n)) {
        const double r = m_ctx.graph.road_half_width_m[n] + kJunctionClearM;
        blocked.push_back({s - r, s + r});
      }
    }
    if (const auto it = m_crossings_by_way.find(w); it != m_crossings_by_way.end()) {
      for (double s : it->second) {
        const double r = kZebraHalfLengthM + kFurtOffsetM + kCrossingClearM;
        blocked.push_back({s - r, s + r});
      }
    }
    std::sort(blocked.begin(), blocked.end(),
              [](const Interval& x, const Interval& y) { return x.a < y.a; });
    std::vector<Interval> allowed;
    double cursor = 0;
    for (const Interval& b : blocked) {
      if (b.a > cursor) allowed.push_back({cursor, std::min(b.a, length)});
      cursor = std::max(cursor, b.b);
    }
    if (cursor < length) allowed.push_back({cursor, length});
    // Pieces shorter than this between two zones would be stray fragments of a dash.
    std::erase_if(allowed, [](const Interval& iv) { return iv.b - iv.a < kMinMarkedRunM; });
    return allowed;
  }

  void lines(uint32_t w) {
    const StreetWay& way = m_ctx.osm.streets[w];
    if (!marked(way.road_class) || way.width_m < 3.0) return;
    const bool fast = way.road_class <= RoadClass::Trunk;
    const bool major = way.road_class <= RoadClass::Primary;
    const double narrow = way.road_class == RoadClass::Motorway ? kMotorwayLineM : kNarrowLineM;
    const double dash = fast ? 6.0 : 3.0, gap = fast ? 12.0 : 6.0;
    const LaneLayout l = layoutOf(way);
    const auto allowed = allowedIntervals(w);
    if (allowed.empty()) return;
    const int lanes = l.forward + l.backward;
    for (int k = 1; k < lanes; ++k) {
      const double lateral = l.half - k * l.lane;
      const bool centre = k == l.backward;
      // Solid centre line on major roads with four or more lanes; else guide lines.
      const bool solid = centre && major && lanes >= 4;
      line(w, allowed, lateral, narrow, solid ? 0.0 : dash, gap);
    }
    if (major) {
      const double edge = way.road_class == RoadClass::Motorway ? 0.3 : kMotorwayLineM;
      line(w, allowed, l.half - kEdgeInsetM - edge * 0.5, edge, 0.0, 0.0);
      line(w, allowed, -l.half + kEdgeInsetM + edge * 0.5, edge, 0.0, 0.0);
    }
    if (way.width_m >= 2 * kCycleLaneWidthM + 3.0) {
      const double lateral = l.half - kCycleLaneWidthM;
      if (hasLeft(way.cycleway_lane)) line(w, allowed, lateral, kBroadLineM, 0.0, 0.0);
      if (hasRight(way.cycleway_lane)) line(w, allowed, -lateral, kBroadLineM, 0.0, 0.0);
    }
  }

  // The carriageway to paint a crossing at `node` on: the highest class drawn road through it.
  std::optional<std::pair<uint32_t, double>> roadAt(uint32_t node) const {
    std::optional<std::pair<uint32_t, double>> best;
    for (const auto& inc : m_ctx.graph.at(node)) {
      const StreetWay& way = m_ctx.osm.streets[inc.way];
      if (!m_ctx.drawn(inc.way) || !isVehicleRoad(way.road_class)) continue;
      if (!best || way.road_class < m_ctx.osm.streets[best->first].road_class) {
        best = std::make_pair(inc.way, m_ctx.node_s[inc.way][inc.index]);
      }
    }
    return best;
  }

  void addCrossing(uint32_t way, double s, CrossingKind kind) {
    if (kind == CrossingKind::Unmarked || kind == CrossingKind::None) return;
    auto& list = m_crossings_by_way[way];
    for (double other : list) {
      if (std::abs(other - s) < kCrossingMergeM) return;
    }
    list.push_back(s);
    m_crossings.push_back({way, s, kind});
  }

  void collectCrossings() {
    const auto& nodes = m_ctx.osm.street_nodes;
    for (uint32_t n = 0; n < nodes.size(); ++n) {
      if (nodes[n].crossing == CrossingKind::None) continue;
      if (const auto road = roadAt(n)) addCrossing(road->first, road->second, nodes[n].crossing);
    }
    // footway=crossing ways: at a node shared with a road, else where they cross one.
    std::vector<uint32_t> unmatched;
    for (uint32_t w = 0; w < m_ctx.osm.streets.size(); ++w) {
      const StreetWay& way = m_ctx.osm.streets[w];
      if (!way.crossing || isVehicleRoad(way.road_class) || m_ctx.lines[w].points.empty()) continue;
      bool shared = false;
      for (uint32_t n : way.nodes) {
        const auto road = roadAt(n);
        if (!road) continue;
        shared = true;
        if (nodes[n].crossing == CrossingKind::None)
          addCrossing(road->first, road->second, way.crossing_kind);
      }
      if (!shared) unmatched.push_back(w);
    }
    if (!unmatched.empty()) crossUnmatched(unmatched);
  }

  void crossUnmatched(const std::vector<uint32_t>& ways) {
    const auto& streets = m_ctx.osm.streets;
    auto cell = [](glm::dvec2 p) {
      return std::make_pair(static_cast<int64_t>(std::floor(p.x / kGridCellM)),
                            static_cast<int64_t>(std::floor(p.y / kGridCellM)));
    };
    auto key = [](int64_t x, int64_t y) { return (x << 32) ^ (y & 0xffffffff); };
    std::unordered_map<int64_t, std::vector<std::pair<uint32_t, uint32_t>>> grid;
    for (uint32_t w = 0; w < streets.size(); ++w) {
      if (!m_ctx.drawn(w) || !isVehicleRoad(streets[w].road_class)) continue;
      const auto& pts = m_ctx.lines[w].points;
      for (uint32_t i = 0; i + 1 < pts.size(); ++i) {
        const auto [x0, y0] = cell(glm::min(pts[i], pts[i + 1]));
        const auto [x1, y1] = cell(glm::max(pts[i], pts[i + 1]));
        for (int64_t x = x0; x <= x1; ++x)
          for (int64_t y = y0; y <= y1; ++y) grid[key(x, y)].emplace_back(w, i);
      }
    }
    for (uint32_t w : ways) {
      const auto& pts = m_ctx.lines[w].points;
      for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        const auto [x0, y0] = cell(glm::min(pts[i], pts[i + 1]));
        const auto [x1, y1] = cell(glm::max(pts[i], pts[i + 1]));
        for (int64_t x = x0; x <= x1; ++x)
          for (int64_t y = y0; y <= y1; ++y) {
            const auto it = grid.find(key(x, y));
            if (it == grid.end()) continue;
            for (const auto& [road, seg] : it->second) {
              const Polyline& rl = m_ctx.lines[road];
              const auto hit =
                  segmentIntersection(pts[i], pts[i + 1], rl.points[seg], rl.points[seg + 1]);
              if (!hit) continue;
              const double s = rl.s[seg] + hit->y * (rl.s[seg + 1] - rl.s[seg]);
              addCrossing(road, s, streets[w].crossing_kind);
            }
          }
      }
    }
  }

  void paintCrossing(const Crossing& c) {
    const StreetWay& way = m_ctx.osm.streets[c.way];
    const double half = way.width_m * 0.5 - kEdgeInsetM;
    if (half <= 0.5) return;
    if (c.kind == CrossingKind::TrafficSignals) {
      // Two broken lines across the road ("Fussgaengerfurt").
      for (double u : {-kFurtOffsetM, kFurtOffsetM}) {
        for (double v = -half; v < half; v += kFurtDashM + kFurtGapM) {
          box(c.way, c.s, u - kNarrowLineM, u + kNarrowLineM, v, std::min(v + kFurtDashM, half));
        }
      }
    } else {
      const int bars = static_cast<int>((2 * half + kZebraGapM) / (kZebraBarM + kZebraGapM));
      const double total = bars * kZebraBarM + (bars - 1) * kZebraGapM;
      for (int i = 0; i < bars; ++i) {
        const double v = -total * 0.5 + i * (kZebraBarM + kZebraGapM);
        box(c.way, c.s, -kZebraHalfLengthM, kZebraHalfLengthM, v, v + kZebraBarM);
      }
    }
    ++m_ctx.stats.crossings;
  }

  void stopLines() {
    const auto& nodes = m_ctx.osm.street_nodes;
    for (uint32_t n = 0; n < nodes.size(); ++n) {
      const StreetNode& node = nodes[n];
      if (!node.traffic_signals && !node.stop) continue;
      for (const auto& inc : m_ctx.graph.at(n)) {
        const StreetWay& way = m_ctx.osm.streets[inc.way];
        if (!m_ctx.drawn(inc.way) || !isVehicleRoad(way.road_class)) continue;
        const double length = m_ctx.lines[inc.way].length();
        const double s = m_ctx.node_s[inc.way][inc.index];
        const double d = stopLineDistance(m_ctx, n);
        const LaneLayout l = layoutOf(way);
        const double divider = l.shared ? 0.0 : l.divider();
        const double inset = 0.1;
        const bool forward_ok =
            way.oneway != Oneway::Backward && node.signal_direction != NodeDirection::Backward;
        const bool backward_ok =
            way.oneway != Oneway::Forward && node.signal_direction != NodeDirection::Forward;
        if (forward_ok && inc.index > 0 && s - d > 0.5) {
          const double left = way.oneway == Oneway::Forward ? l.half : divider;
          box(inc.way, s - d, -kStopLineHalfM, kStopLineHalfM, -l.half + inset, left - inset);
          ++m_ctx.stats.stop_lines;
        }
        if (backward_ok && inc.index + 1 < way.nodes.size() && s + d < length - 0.5) {
          const double right = way.oneway == Oneway::Backward ? -l.half : divider;
          box(inc.way, s + d, -kStopLineHalfM, kStopLineHalfM, right + inset, l.half - inset);
          ++m_ctx.stats.stop_lines;
        }
      }
    }
  }

  GroundContext& m_ctx;
  std::vector<Crossing> m_crossings;
  std::unordered_map<uint32_t, std::vector<double>> m_crossings_by_way;
};

}  // namespace

double stopLineDistance(const GroundContext& ctx, uint32_t n) {
  const StreetNode& node = ctx.osm.street_nodes[n];
  double d = kStopDistanceM;
  if (node.crossing == CrossingKind::Zebra || node.crossing == CrossingKind::TrafficSignals) {
    d += kZebraHalfLengthM + kFurtOffsetM * 0.5;
  }
  if (ctx.graph.isJunction(n)) d = std::max(d, ctx.graph.road_half_width_m[n] + 1.5);
  return d;
}

void addMarkings(GroundContext& ctx) { MarkingPainter(ctx).run(); }

}  // namespace polis
