#include "city/roof_inference.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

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

double ringArea(const Ring& r) {
  double a = 0;
  for (size_t i = 0, n = r.size(); i < n; ++i) a += r[i].x * r[(i + 1) % n].y - r[(i + 1) % n].x * r[i].y;
  return 0.5 * std::abs(a);
}

}  // namespace

RoofInferenceStats inferMissingRoofShapes(std::vector<BuildingRecord>& records) {
  RoofInferenceStats stats;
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
    }
  }
  return stats;
}

}  // namespace polis
