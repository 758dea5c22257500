#include "city/roof_inference.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>
#include <tuple>
#include <unordered_map>

#include "city/footprint.hpp"

namespace polis {

namespace {

// Types that are pitched by default when small enough; everything else stays flat
// (retail, offices, industry, garages, parking decks and the like usually are).
constexpr std::array<std::string_view, 16> kPitchedTypes{
    "house", "detached", "semidetached_house", "terrace", "farm", "farmhouse", "barn",
    "residential", "apartments", "yes", "church", "chapel", "school", "kindergarten", "hotel",
    "civic"};

constexpr double kMinAreaM2 = 30;    // smaller: sheds, kiosks, annexes — usually flat
constexpr double kMaxAreaM2 = 900;   // larger: modern blocks and halls — usually flat
constexpr double kMaxLevels = 6;     // taller buildings in these towns are post-war and flat
constexpr double kHipAreaM2 = 350;   // large pitched roofs are mostly hipped
constexpr double kSquareAspect = 1.25;  // near-square footprints get a hipped roof, not a ridge

// Walls shared with a neighbour: OSM terraces share nodes, so a shared wall is an edge that
// another building has too. Keys are endpoints on a 5 cm grid, in either direction.
using EdgeKey = std::array<int64_t, 4>;

EdgeKey edgeKey(glm::dvec2 a, glm::dvec2 b) {
  auto q = [](double v) { return static_cast<int64_t>(std::llround(v * 20.0)); };
  EdgeKey k{q(a.x), q(a.y), q(b.x), q(b.y)};
  if (std::tie(k[0], k[1]) > std::tie(k[2], k[3])) k = {k[2], k[3], k[0], k[1]};
  return k;
}

struct EdgeKeyHash {
  std::size_t operator()(const EdgeKey& k) const {
    uint64_t h = 1469598103934665603ull;
    for (int64_t v : k) h = (h ^ static_cast<uint64_t>(v)) * 1099511628211ull;
    return h;
  }
};

using EdgeCounts = std::unordered_map<EdgeKey, int, EdgeKeyHash>;

EdgeCounts countOuterEdges(const std::vector<BuildingRecord>& records) {
  EdgeCounts counts;
  for (const auto& r : records)
    for (const auto& poly : r.polygons)
      for (size_t i = 0, n = poly.outer.size(); i < n; ++i)
        ++counts[edgeKey(poly.outer[i], poly.outer[(i + 1) % n])];
  return counts;
}

// A terraced house shares its long side walls with its neighbours and has its ridge parallel
// to the street, across its long axis; a detached house's ridge follows its long axis.
bool sharesLongSides(const Ring& ring, const footprint::OrientedBox& box, const EdgeCounts& edges) {
  double shared_long = 0, shared_short = 0;
  for (size_t i = 0, n = ring.size(); i < n; ++i) {
    const glm::dvec2 a = ring[i], b = ring[(i + 1) % n];
    const auto it = edges.find(edgeKey(a, b));
    if (it == edges.end() || it->second < 2) continue;
    const glm::dvec2 d = b - a;
    const double along = std::abs(d.x * box.long_axis.x + d.y * box.long_axis.y);
    const double across = std::abs(d.x * box.short_axis.x + d.y * box.short_axis.y);
    (along >= across ? shared_long : shared_short) += std::hypot(d.x, d.y);
  }
  return shared_long > 0.5 * box.long_m && shared_long > shared_short;
}

double ringArea(const Ring& r) {
  double a = 0;
  for (size_t i = 0, n = r.size(); i < n; ++i) a += r[i].x * r[(i + 1) % n].y - r[(i + 1) % n].x * r[i].y;
  return 0.5 * std::abs(a);
}

}  // namespace

RoofInferenceStats inferMissingRoofShapes(std::vector<BuildingRecord>& records) {
  RoofInferenceStats stats;
  const EdgeCounts edges = countOuterEdges(records);
  for (auto& r : records) {
    if (!r.roof_shape.empty() || r.is_part) continue;
    const bool pitched_type =
        std::find(kPitchedTypes.begin(), kPitchedTypes.end(), r.building_type) != kPitchedTypes.end();
    const bool single_simple = r.polygons.size() == 1 && r.polygons[0].holes.empty() &&
                               r.polygons[0].outer.size() >= 3;
    const double area = single_simple ? ringArea(r.polygons[0].outer) : 0;
    const bool tall = (r.levels && *r.levels > kMaxLevels) || (r.height_m && *r.height_m > 3.5 * kMaxLevels);
    if (!pitched_type || !single_simple || tall || area < kMinAreaM2 || area > kMaxAreaM2) {
      ++stats.kept_flat;
      continue;
    }
    const auto box = footprint::orientedBox(r.polygons[0].outer);
    const double aspect = box.short_m > 0 ? box.long_m / box.short_m : 1;
    if (area > kHipAreaM2 || aspect < kSquareAspect) {
      r.roof_shape = "hipped";
      ++stats.hipped;
    } else {
      r.roof_shape = "gabled";
      ++stats.gabled;
      if (r.roof_orientation == RoofOrientation::Unspecified &&
          sharesLongSides(r.polygons[0].outer, box, edges)) {
        r.roof_orientation = RoofOrientation::Across;
        ++stats.terraced;
      }
    }
  }
  return stats;
}

}  // namespace polis
