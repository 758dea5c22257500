// Turn arrows: turn:lanes values -> arrow shapes (a union of bars and heads, triangulated once
// per combination) placed in each lane a few metres before the stop line of a junction.
#include "city/ground_arrows.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <mutex>
#include <optional>
#include <numbers>
#include <string>

#include "city/ground_builder.hpp"

namespace polis {
namespace {

constexpr double kShaftHalfM = 0.12;
constexpr double kThroughHeadStartM = 3.7;  // the straight head runs from here to the tip
constexpr double kThroughHeadHalfM = 0.45;
constexpr double kBranchAtM = 3.0;  // where turn branches leave the shaft
constexpr double kTurnHeadHalfM = 0.4;
constexpr double kTurnHeadLengthM = 0.9;
constexpr double kArrowGapM = 2.0;  // between the stop line and the arrow's tip
// A crossing's painted zone on each side of it (half the zebra, the signal lines, a margin).
constexpr double kCrossingZoneM = 4.0;
constexpr double kEndClearM = 0.5;

using Triangle2 = std::array<glm::dvec2, 3>;

struct TurnName {
  std::string_view name;
  uint16_t bit;
};
constexpr std::array<TurnName, 10> kTurnNames{{{"through", kTurnThrough},
                                               {"left", kTurnLeft},
                                               {"right", kTurnRight},
                                               {"slight_left", kTurnSlightLeft},
                                               {"slight_right", kTurnSlightRight},
                                               {"sharp_left", kTurnSharpLeft},
                                               {"sharp_right", kTurnSharpRight},
                                               {"merge_to_left", kTurnMergeToLeft},
                                               {"merge_to_right", kTurnMergeToRight},
                                               {"reverse", kTurnReverse}}};

glm::dvec2 dirAt(double deg) {
  const double a = deg * std::numbers::pi / 180.0;
  return {std::cos(a), std::sin(a)};
}

// A bar of the shaft's width from a to b, reaching kShaftHalfM beyond a so joints close.
clip::Path bar(glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 d = glm::normalize(b - a), n = leftOf(d) * kShaftHalfM;
  const glm::dvec2 a0 = a - d * kShaftHalfM;
  return {clip::toInt(a0 - n), clip::toInt(b - n), clip::toInt(b + n), clip::toInt(a0 + n)};
}

// A head whose base is centred on `at`, pointing along `d`.
clip::Path head(glm::dvec2 at, glm::dvec2 d, double half, double length) {
  const glm::dvec2 n = leftOf(d) * half;
  return {clip::toInt(at - n - d * 0.01), clip::toInt(at + d * length),
          clip::toInt(at + n - d * 0.01)};
}

// A branch leaving the shaft at `from` through `points`, with a head on its last segment.
void branch(clip::Paths& out, glm::dvec2 from, std::vector<glm::dvec2> points) {
  points.insert(points.begin(), from);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) out.push_back(bar(points[i], points[i + 1]));
  const glm::dvec2 d = glm::normalize(points.back() - points[points.size() - 2]);
  out.push_back(head(points.back(), d, kTurnHeadHalfM, kTurnHeadLengthM));
}

// One side of the arrow (left: sign +1, right: -1).
void sideBranches(clip::Paths& out, uint16_t arrows, double sign, glm::dvec2 at) {
  const bool left = sign > 0;
  auto turn = [&](double deg, double length) {
    const glm::dvec2 d = dirAt(deg);
    branch(out, at, {at + glm::dvec2(d.x, sign * d.y) * length});
  };
  if (arrows & (left ? kTurnLeft : kTurnRight)) turn(90, 0.35);
  if (arrows & (left ? kTurnSlightLeft : kTurnSlightRight)) turn(45, 0.6);
  if (arrows & (left ? kTurnSharpLeft : kTurnSharpRight)) turn(135, 0.45);
}

std::vector<Triangle2> buildShape(uint16_t arrows) {
  clip::Paths pieces;
  const glm::dvec2 base(0, 0), fork(kBranchAtM, 0);
  const bool merges = (arrows & (kTurnMergeToLeft | kTurnMergeToRight)) != 0;
  const bool through = (arrows & kTurnThrough) != 0;
  // Merge arrows bend the whole shaft over: from 2 m on, 20 degrees towards the target lane.
  const glm::dvec2 bend(2.0, 0);
  double top = through ? kThroughHeadStartM : kBranchAtM;
  if (merges && !through) top = std::min(top, bend.x);
  pieces.push_back(bar(base, {top, 0}));
  if (through) {
    pieces.push_back(head({kThroughHeadStartM, 0}, {1, 0}, kThroughHeadHalfM,
                          kArrowLengthM - kThroughHeadStartM));
  }
  sideBranches(pieces, arrows, 1.0, fork);
  sideBranches(pieces, arrows, -1.0, fork);
  for (const double sign : {1.0, -1.0}) {
    if (!(arrows & (sign > 0 ? kTurnMergeToLeft : kTurnMergeToRight))) continue;
    const glm::dvec2 d = dirAt(20);
    branch(pieces, bend, {bend + glm::dvec2(d.x, sign * d.y) * 1.5});
  }
  if (arrows & kTurnReverse) {
    // A U: left off the shaft, back down, the head pointing against the travel direction.
    branch(pieces, fork, {fork + glm::dvec2(0, 0.7), fork + glm::dvec2(-0.8, 0.7)});
  }
  clip::Box box;
  box.add(pieces);
  std::vector<Triangle2> out;
  for (const Polygon& polygon : clip::clipToRectRegion(pieces, box).polygons) {
    Triangulation tri;
    if (!triangulatePolygon(polygon, tri)) continue;
    for (const auto& t : tri.triangles)
      out.push_back({tri.points[t[0]], tri.points[t[1]], tri.points[t[2]]});
  }
  return out;
}

std::string lower(std::string_view s) {
  std::string out;
  for (char c : s)
    if (c != ' ' && c != '\t') out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

TurnLaneValue parseTurnLane(std::string_view value) {
  TurnLaneValue result;
  const std::string v = lower(value);
  std::size_t start = 0;
  while (start <= v.size()) {
    const std::size_t end = std::min(v.find(';', start), v.size());
    const std::string_view part = std::string_view(v).substr(start, end - start);
    start = end + 1;
    if (part.empty() || part == "none") continue;
    const auto it = std::find_if(kTurnNames.begin(), kTurnNames.end(),
                                 [&](const TurnName& t) { return t.name == part; });
    if (it == kTurnNames.end()) {
      result.unknown = true;
    } else {
      result.arrows |= it->bit;
    }
  }
  return result;
}

const std::vector<std::array<glm::dvec2, 3>>& arrowTriangles(uint16_t arrows) {
  static std::mutex mutex;
  static std::map<uint16_t, std::vector<Triangle2>> cache;
  std::lock_guard lock(mutex);
  auto it = cache.find(arrows);
  if (it == cache.end()) {
    it = cache.emplace(arrows, arrows ? buildShape(arrows) : std::vector<Triangle2>{}).first;
  }
  return it->second;
}

namespace {

class ArrowPainter {
 public:
  ArrowPainter(GroundContext& ctx, const std::unordered_map<uint32_t, std::vector<double>>& crossings,
               std::vector<LaneArrow>& arrows)
      : m_ctx(ctx), m_crossings(crossings), m_arrows(arrows) {}

  void way(uint32_t w) {
    const StreetWay& way = m_ctx.osm.streets[w];
    bool warned = false;
    for (const bool forward : {true, false}) {
      const auto& turns = forward ? way.turn_lanes_forward : way.turn_lanes_backward;
      if (turns.empty()) continue;
      const uint32_t end = forward ? way.nodes.back() : way.nodes.front();
      const StreetNode& node = m_ctx.osm.street_nodes[end];
      // Arrows announce a junction; a way merely split where its tags change gets none.
      if (!m_ctx.graph.isJunction(end) && !node.traffic_signals && !node.stop) continue;
      const LaneLayout l = layoutOf(way);
      const int lanes = forward ? l.forward : l.backward;
      // More entries than lanes is common and deliberate: turn:lanes lists the cycle or bus
      // lane on the right that `lanes` leaves out (bicycle:lanes says so). The first `lanes`
      // entries are the carriageway's. Fewer entries leave no way to tell which lanes they are.
      if (static_cast<int>(turns.size()) < lanes) {
        if (!warned) {
          m_ctx.diagnostics.warn("bad-tag", "way " + std::to_string(way.osm_id),
                                 "turn:lanes lists " + std::to_string(turns.size()) +
                                     " lanes, the way has " + std::to_string(lanes) +
                                     " in that direction; no turn arrows");
        }
        warned = true;
        continue;
      }
      const auto span = placeSpan(w, forward, stopLineDistance(m_ctx, end) + kArrowGapM);
      if (!span) continue;
      for (int lane = 0; lane < lanes; ++lane) {
        const TurnLaneValue value = parseTurnLane(turns[lane]);
        if (value.unknown && !warned) {
          m_ctx.diagnostics.warn("bad-tag", "way " + std::to_string(way.osm_id),
                                 "turn:lanes value '" + turns[lane] +
                                     "' has a part that is no turn; that part is not painted");
          warned = true;
        }
        if (value.arrows == 0) continue;
        const double lateral = forward ? l.divider() - (lane + 0.5) * l.lane
                                       : l.divider() + (lane + 0.5) * l.lane;
        paint(w, forward, lane, value.arrows, *span, lateral);
      }
    }
  }

 private:
  // Arc-length span [s0, s1] of the arrows on the way: the tip `clear` metres before the end
  // the traffic drives to, moved back past any crossing or junction zone it would cover.
  std::optional<std::pair<double, double>> placeSpan(uint32_t w, bool forward, double clear) const {
    const StreetWay& way = m_ctx.osm.streets[w];
    const double length = m_ctx.lines[w].length();
    std::vector<std::pair<double, double>> zones;
    if (const auto it = m_crossings.find(w); it != m_crossings.end()) {
      for (double s : it->second) zones.emplace_back(s - kCrossingZoneM, s + kCrossingZoneM);
    }
    for (std::size_t i = 1; i + 1 < way.nodes.size(); ++i) {
      if (!m_ctx.graph.isJunction(way.nodes[i])) continue;
      const double r = m_ctx.graph.road_half_width_m[way.nodes[i]] + 1.0;
      zones.emplace_back(m_ctx.node_s[w][i] - r, m_ctx.node_s[w][i] + r);
    }
    // Distance from the end, measured against the travel direction.
    double tip = clear;
    for (bool moved = true; moved;) {
      moved = false;
      for (const auto& [a, b] : zones) {
        const double za = forward ? length - b : a, zb = forward ? length - a : b;
        if (tip < zb && tip + kArrowLengthM > za) {
          tip = zb;
          moved = true;
        }
      }
    }
    if (tip + kArrowLengthM > length - kEndClearM) return std::nullopt;
    return forward ? std::make_pair(length - tip - kArrowLengthM, length - tip)
                   : std::make_pair(tip, tip + kArrowLengthM);
  }

  void paint(uint32_t w, bool forward, int lane, uint16_t bits, std::pair<double, double> span,
             double lateral) {
    const Polyline& line = m_ctx.lines[w];
    const double mid = 0.5 * (span.first + span.second);
    const glm::dvec2 t = tangentAt(line, mid);
    const glm::dvec2 dir = forward ? t : -t, left = leftOf(dir);
    const glm::dvec2 centre = pointAt(line, mid) + leftOf(t) * lateral;
    LaneArrow arrow;
    arrow.way = w;
    arrow.forward = forward;
    arrow.lane = lane;
    arrow.arrows = bits;
    arrow.base = centre - dir * (kArrowLengthM * 0.5);
    arrow.tip = centre + dir * (kArrowLengthM * 0.5);
    arrow.direction = dir;
    const double s_base = forward ? span.first : span.second;
    for (const auto& tri : arrowTriangles(bits)) {
      std::array<glm::dvec3, 3> corners;
      for (int k = 0; k < 3; ++k) {
        const glm::dvec2 p = arrow.base + dir * tri[k].x + left * tri[k].y;
        const double s = s_base + (forward ? tri[k].x : -tri[k].x);
        corners[k] = {p.x, p.y, m_ctx.surfaceZ(w, p, s) + kMarkingLayerZ};
      }
      m_ctx.builder.addTriangle(GroundLayer::Markings, GroundMaterial::MarkingWhite, corners);
    }
    m_arrows.push_back(arrow);
  }

  GroundContext& m_ctx;
  const std::unordered_map<uint32_t, std::vector<double>>& m_crossings;
  std::vector<LaneArrow>& m_arrows;
};

}  // namespace

void addLaneArrows(GroundContext& ctx,
                   const std::unordered_map<uint32_t, std::vector<double>>& crossings_by_way,
                   std::vector<LaneArrow>& arrows) {
  ArrowPainter painter(ctx, crossings_by_way, arrows);
  for (uint32_t w = 0; w < ctx.osm.streets.size(); ++w) {
    const StreetWay& way = ctx.osm.streets[w];
    if (!ctx.drawn(w) || !isVehicleRoad(way.road_class)) continue;
    if (way.turn_lanes_forward.empty() && way.turn_lanes_backward.empty()) continue;
    painter.way(w);
  }
}

}  // namespace polis
