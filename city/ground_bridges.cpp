// Bridges: deck profiles over chains of bridge ways, deck strips with sides and underside,
// and pillars.
#include <algorithm>
#include <cmath>
#include <optional>
#include <unordered_map>

#include "city/ground_builder.hpp"

namespace polis {
namespace {

constexpr double kRisePerLayerM = 5.0;
// Ramps take a third of the bridge at most, and at most this many metres per metre of rise.
constexpr double kRampShare = 1.0 / 3.0;
constexpr double kRampPerRise = 10.0;
constexpr double kDeckThicknessM = 0.8;
constexpr double kDeckSampleStepM = 2.0;  // fine enough for the smoothstep ramps
constexpr double kPillarSpacingM = 20.0;
constexpr double kPillarHalfSizeM = 0.5;
// Pillars only where the deck clears the ground by this much (not on the ramps' feet).
constexpr double kPillarMinClearanceM = 2.5;

struct BridgeEnd {
  uint32_t way;
  bool at_start;
};

}  // namespace

double DeckProfile::riseAt(double c) const {
  if (!raised) return 0.0;
  const double from_end = std::min(c, chain_length - c);
  if (ramp <= 0 || from_end >= ramp) return rise;
  const double r = std::clamp(from_end / ramp, 0.0, 1.0);
  return rise * r * r * (3.0 - 2.0 * r);  // smoothstep: no kink where ramp meets deck
}

double DeckProfile::at(double s) const {
  const double c = chainS(s);
  const double t = chain_length > 0 ? std::clamp(c / chain_length, 0.0, 1.0) : 0.0;
  return base_start + (base_end - base_start) * t + riseAt(c);
}

void computeBridgeProfiles(GroundContext& ctx) {
  const auto& streets = ctx.osm.streets;
  ctx.decks.assign(streets.size(), DeckProfile{});
  std::unordered_map<uint32_t, std::vector<BridgeEnd>> ends;
  auto isBridge = [&](uint32_t w) { return streets[w].bridge && ctx.drawn(w); };
  for (uint32_t w = 0; w < streets.size(); ++w) {
    if (!isBridge(w)) continue;
    ends[streets[w].nodes.front()].push_back({w, true});
    ends[streets[w].nodes.back()].push_back({w, false});
  }
  // The other bridge way at `node` when exactly two bridge ends meet there.
  auto neighbour = [&](uint32_t node, uint32_t way) -> std::optional<BridgeEnd> {
    const auto& list = ends[node];
    if (list.size() != 2) return std::nullopt;
    const BridgeEnd& other = list[0].way == way ? list[1] : list[0];
    if (other.way == way) return std::nullopt;  // a closed bridge way
    return other;
  };

  std::vector<char> assigned(streets.size(), 0);
  for (uint32_t w = 0; w < streets.size(); ++w) {
    if (!isBridge(w) || assigned[w]) continue;
    // Chain of (way, forward) in travel order; grown at both ends.
    std::vector<std::pair<uint32_t, bool>> chain{{w, true}};
    assigned[w] = 1;
    while (true) {
      const auto [tail, forward] = chain.back();
      const uint32_t node = forward ? streets[tail].nodes.back() : streets[tail].nodes.front();
      const auto next = neighbour(node, tail);
      if (!next || assigned[next->way]) break;
      assigned[next->way] = 1;
      chain.emplace_back(next->way, next->at_start);
    }
    while (true) {
      const auto [head, forward] = chain.front();
      const uint32_t node = forward ? streets[head].nodes.front() : streets[head].nodes.back();
      const auto previous = neighbour(node, head);
      if (!previous || assigned[previous->way]) break;
      assigned[previous->way] = 1;
      chain.insert(chain.begin(), {previous->way, !previous->at_start});
    }

    double length = 0;
    int layer = 1;
    for (const auto& [way, forward] : chain) {
      length += ctx.lines[way].length();
      layer = std::max(layer, streets[way].layer);
    }
    const auto [first, first_forward] = chain.front();
    const auto [last, last_forward] = chain.back();
    const auto& first_line = ctx.lines[first];
    const auto& last_line = ctx.lines[last];
    DeckProfile profile;
    profile.raised = true;
    profile.chain_length = length;
    profile.rise = layer * kRisePerLayerM;
    profile.ramp = std::min(length * kRampShare, profile.rise * kRampPerRise);
    profile.base_start =
        ctx.builder.groundAt(first_forward ? first_line.points.front() : first_line.points.back());
    profile.base_end =
        ctx.builder.groundAt(last_forward ? last_line.points.back() : last_line.points.front());
    double offset = 0;
    for (const auto& [way, forward] : chain) {
      DeckProfile& deck = ctx.decks[way];
      deck = profile;
      deck.way_length = ctx.lines[way].length();
      deck.reversed = !forward;
      deck.chain_offset = offset;
      offset += deck.way_length;
    }
  }
}

void addBridge(GroundContext& ctx, uint32_t w) {
  const StreetWay& way = ctx.osm.streets[w];
  const Polyline& line = ctx.lines[w];
  const DeckProfile& deck = ctx.decks[w];
  const bool road = isVehicleRoad(way.road_class);
  const GroundLayer layer = road ? GroundLayer::Roads : GroundLayer::Paths;
  const GroundMaterial material = road ? roadMaterial(way) : pathMaterial(way);
  const double surface_z = road ? kRoadLayerZ : kPathLayerZ;
  const double half = way.width_m * 0.5;
  const double sidewalk = road ? way.sidewalk_width_m : 0.0;
  const double left_edge = half + (hasLeft(way.sidewalk) && road ? sidewalk : 0.0);
  const double right_edge = half + (hasRight(way.sidewalk) && road ? sidewalk : 0.0);

  const auto frames = sampleFrames(line, kDeckSampleStepM);
  auto at = [&](const LineFrame& f, double lateral, double dz) {
    const glm::dvec2 p = f.point + f.left * lateral;
    return glm::dvec3(p.x, p.y, deck.at(f.s) + dz);
  };
  auto strip = [&](GroundLayer l, GroundMaterial m, double right, double left, double dz,
                   const LineFrame& a, const LineFrame& b) {
    ctx.builder.addQuad(l, m,
                        {at(a, right, dz), at(b, right, dz), at(b, left, dz), at(a, left, dz)});
  };
  for (std::size_t i = 0; i + 1 < frames.size(); ++i) {
    const LineFrame& a = frames[i];
    const LineFrame& b = frames[i + 1];
    strip(layer, material, -half, half, surface_z, a, b);
    if (road && hasLeft(way.sidewalk)) {
      strip(GroundLayer::Paths, GroundMaterial::Sidewalk, half, left_edge, kPathLayerZ, a, b);
    }
    if (road && hasRight(way.sidewalk)) {
      strip(GroundLayer::Paths, GroundMaterial::Sidewalk, -right_edge, -half, kPathLayerZ, a, b);
    }
    // Sides and underside: a slab, so the deck does not look paper-thin from below.
    const GroundLayer s = GroundLayer::Structures;
    const GroundMaterial m = GroundMaterial::BridgeStructure;
    const double bottom = -kDeckThicknessM;
    ctx.builder.addQuad(s, m,
                        {at(a, left_edge, surface_z), at(b, left_edge, surface_z),
                         at(b, left_edge, bottom), at(a, left_edge, bottom)});
    ctx.builder.addQuad(s, m,
                        {at(a, -right_edge, surface_z), at(a, -right_edge, bottom),
                         at(b, -right_edge, bottom), at(b, -right_edge, surface_z)});
    ctx.builder.addQuad(s, m,
                        {at(a, left_edge, bottom), at(b, left_edge, bottom),
                         at(b, -right_edge, bottom), at(a, -right_edge, bottom)});
  }

  // Pillars at chain arc lengths k * spacing that fall on this way, under the centreline
  // (two under wide decks), down to the terrain.
  const double c0 = deck.chainS(0), c1 = deck.chainS(deck.way_length);
  const double lo = std::min(c0, c1), hi = std::max(c0, c1);
  for (double c = std::ceil(lo / kPillarSpacingM) * kPillarSpacingM; c < hi; c += kPillarSpacingM) {
    if (c <= 0 || deck.riseAt(c) < kPillarMinClearanceM) continue;
    const double s =
        deck.reversed ? deck.chain_offset + deck.way_length - c : c - deck.chain_offset;
    const glm::dvec2 t = tangentAt(line, s);
    const glm::dvec2 n = leftOf(t);
    const double top = deck.at(s) - kDeckThicknessM;
    const double spread = left_edge + right_edge > 10.0 ? (left_edge + right_edge) * 0.25 : 0.0;
    for (double lateral :
         spread > 0 ? std::vector<double>{-spread, spread} : std::vector<double>{0.0}) {
      const glm::dvec2 centre = pointAt(line, s) + n * lateral;
      const double ground = ctx.builder.groundAt(centre);
      const glm::dvec2 corners[4] = {centre - t * kPillarHalfSizeM - n * kPillarHalfSizeM,
                                     centre + t * kPillarHalfSizeM - n * kPillarHalfSizeM,
                                     centre + t * kPillarHalfSizeM + n * kPillarHalfSizeM,
                                     centre - t * kPillarHalfSizeM + n * kPillarHalfSizeM};
      for (int k = 0; k < 4; ++k) {
        const glm::dvec2 p = corners[k], q = corners[(k + 1) % 4];
        ctx.builder.addQuad(
            GroundLayer::Structures, GroundMaterial::BridgeStructure,
            {glm::dvec3(p, ground), glm::dvec3(q, ground), glm::dvec3(q, top), glm::dvec3(p, top)});
      }
      ++ctx.stats.pillars;
    }
  }
}

}  // namespace polis
