// Tags -> numbers per OSM Simple 3D Buildings, with defaults for everything untagged.
#include "city/building_spec.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

#include "city/footprint.hpp"

namespace polis {
namespace {

constexpr double kMaxHeightM = 1000;  // taller than any building: a tagging error
constexpr double kMinWallM = 0.01;    // walls lower than this are not drawn
// A default roof never takes more than this share of the building's height.
constexpr double kMaxRoofShare = 0.6;

struct TypeHeight {
  std::string_view type;
  double height_m;
};

// Total heights (roof included) for untagged buildings, from typical storey counts.
constexpr TypeHeight kTypeHeights[] = {
    {"yes", 9},
    {"house", 7},
    {"detached", 7},
    {"semidetached_house", 7},
    {"terrace", 9},
    {"residential", 12},
    {"apartments", 12},
    {"dormitory", 12},
    {"bungalow", 4},
    {"farm", 7},
    {"hotel", 15},
    {"commercial", 10},
    {"retail", 10},
    {"supermarket", 7},
    {"office", 15},
    {"industrial", 8},
    {"warehouse", 8},
    {"manufacture", 8},
    {"garage", 3},
    {"garages", 3},
    {"carport", 2.5},
    {"shed", 3},
    {"hut", 3},
    {"cabin", 3},
    {"kiosk", 3},
    {"toilets", 3},
    {"service", 4},
    {"transformer_tower", 6},
    {"roof", 4},
    {"greenhouse", 4},
    {"barn", 8},
    {"farm_auxiliary", 6},
    {"stable", 5},
    {"church", 20},
    {"chapel", 8},
    {"cathedral", 30},
    {"mosque", 15},
    {"synagogue", 15},
    {"temple", 12},
    {"school", 12},
    {"university", 15},
    {"college", 12},
    {"kindergarten", 6},
    {"hospital", 18},
    {"civic", 12},
    {"public", 12},
    {"government", 15},
    {"train_station", 12},
    {"transportation", 10},
    {"stadium", 20},
    {"sports_hall", 10},
    {"sports_centre", 10},
    {"grandstand", 8},
    {"parking", 10},
    {"tower", 30},
    {"water_tower", 20},
    {"bunker", 6},
    {"castle", 20},
    {"gatehouse", 8},
    {"pavilion", 5},
    {"ruins", 5},
    {"construction", 9},
    {"static_caravan", 3},
    {"boathouse", 5},
    {"silo", 15},
    {"storage_tank", 10},
};

struct ShapeName {
  std::string_view key;  // lower case, '-', '_' and ' ' removed
  RoofShape shape;
};
constexpr ShapeName kShapeNames[] = {
    {"flat", RoofShape::Flat},
    {"gabled", RoofShape::Gabled},
    {"gable", RoofShape::Gabled},
    {"hipped", RoofShape::Hipped},
    {"hip", RoofShape::Hipped},
    {"halfhipped", RoofShape::HalfHipped},
    {"halfhip", RoofShape::HalfHipped},
    {"pyramidal", RoofShape::Pyramidal},
    {"pyramid", RoofShape::Pyramidal},
    {"skillion", RoofShape::Skillion},
    {"monopitched", RoofShape::Skillion},
    {"leanto", RoofShape::Skillion},
    {"gambrel", RoofShape::Gambrel},
    {"mansard", RoofShape::Mansard},
    {"saltbox", RoofShape::Saltbox},
    {"dome", RoofShape::Dome},
    {"onion", RoofShape::Onion},
    {"round", RoofShape::Round},
    {"barrel", RoofShape::Round},
    {"cone", RoofShape::Cone},
    {"conical", RoofShape::Cone},
};

float toLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}
glm::vec3 srgb(float r, float g, float b) { return {toLinear(r), toLinear(g), toLinear(b)}; }

// Deterministic per building and per use (salt), so colours survive re-imports.
uint64_t mix(int64_t id, uint64_t salt) {
  uint64_t z = static_cast<uint64_t>(id) + salt * 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

template <std::size_t N>
glm::vec3 pick(const std::array<glm::vec3, N>& palette, int64_t id, uint64_t salt) {
  return palette[mix(id, salt) % N];
}

// Plaster facades like Aachen's old town: whites, creams, light ochres and greys (sRGB).
const std::array<glm::vec3, 10> kPlaster{srgb(0.93f, 0.91f, 0.86f), srgb(0.90f, 0.86f, 0.76f),
                                         srgb(0.85f, 0.82f, 0.76f), srgb(0.80f, 0.80f, 0.78f),
                                         srgb(0.88f, 0.80f, 0.68f), srgb(0.92f, 0.88f, 0.80f),
                                         srgb(0.76f, 0.72f, 0.66f), srgb(0.86f, 0.76f, 0.66f),
                                         srgb(0.72f, 0.72f, 0.71f), srgb(0.84f, 0.74f, 0.64f)};
const std::array<glm::vec3, 5> kPitchedRoof{srgb(0.60f, 0.25f, 0.18f), srgb(0.50f, 0.22f, 0.17f),
                                            srgb(0.44f, 0.28f, 0.21f), srgb(0.28f, 0.30f, 0.34f),
                                            srgb(0.22f, 0.22f, 0.24f)};
const std::array<glm::vec3, 4> kFlatRoof{srgb(0.55f, 0.55f, 0.55f), srgb(0.47f, 0.47f, 0.46f),
                                         srgb(0.62f, 0.61f, 0.58f), srgb(0.40f, 0.40f, 0.40f)};
const std::array<glm::vec3, 2> kDomeRoof{srgb(0.38f, 0.60f, 0.50f), srgb(0.26f, 0.28f, 0.32f)};

std::optional<glm::vec3> wallMaterialColour(std::string_view m) {
  if (m == "brick" || m == "bricks" || m == "clinker") return srgb(0.62f, 0.30f, 0.22f);
  if (m == "stone" || m == "sandstone") return srgb(0.80f, 0.71f, 0.54f);
  if (m == "limestone" || m == "marble") return srgb(0.87f, 0.84f, 0.76f);
  if (m == "granite" || m == "basalt") return srgb(0.52f, 0.52f, 0.52f);
  if (m == "glass" || m == "mirror") return srgb(0.55f, 0.65f, 0.72f);
  if (m == "wood" || m == "timber") return srgb(0.55f, 0.40f, 0.26f);
  if (m == "timber_framing" || m == "plaster" || m == "render") return std::nullopt;
  if (m == "concrete" || m == "cement_block") return srgb(0.68f, 0.68f, 0.66f);
  if (m == "metal" || m == "steel" || m == "aluminium") return srgb(0.62f, 0.64f, 0.66f);
  if (m == "copper") return srgb(0.38f, 0.60f, 0.50f);
  return std::nullopt;
}

std::optional<glm::vec3> roofMaterialColour(std::string_view m) {
  if (m == "roof_tiles" || m == "tiles" || m == "tile" || m == "clay")
    return srgb(0.60f, 0.25f, 0.18f);
  if (m == "slate") return srgb(0.28f, 0.30f, 0.34f);
  if (m == "metal" || m == "steel" || m == "tin" || m == "zinc") return srgb(0.50f, 0.52f, 0.55f);
  if (m == "copper") return srgb(0.38f, 0.60f, 0.50f);
  if (m == "concrete") return srgb(0.60f, 0.60f, 0.58f);
  if (m == "tar_paper" || m == "asphalt" || m == "bitumen") return srgb(0.30f, 0.30f, 0.30f);
  if (m == "gravel") return srgb(0.55f, 0.53f, 0.50f);
  if (m == "glass") return srgb(0.55f, 0.65f, 0.72f);
  if (m == "thatch") return srgb(0.60f, 0.50f, 0.32f);
  if (m == "grass" || m == "plants") return srgb(0.35f, 0.50f, 0.25f);
  if (m == "wood") return srgb(0.45f, 0.33f, 0.22f);
  if (m == "eternit" || m == "stone") return srgb(0.45f, 0.45f, 0.45f);
  return std::nullopt;
}

bool pitched(RoofShape s) {
  return s != RoofShape::Flat && s != RoofShape::Dome && s != RoofShape::Onion;
}

// Roof height when only the shape is tagged, from the footprint's size.
double defaultRoofHeight(RoofShape shape, const BuildingRecord& record) {
  const Polygon* largest = nullptr;
  double largest_area = 0;
  for (const Polygon& p : record.polygons) {
    const double a = footprint::area(p);
    if (!largest || a > largest_area) largest = &p, largest_area = a;
  }
  double short_m = 8, radius_m = 4;
  if (largest && largest->outer.size() >= 3) {
    short_m = footprint::orientedBox(largest->outer).short_m;
    radius_m = std::sqrt(std::max(largest_area, 0.0) / 3.14159265358979323846);
  }
  switch (shape) {
    case RoofShape::Flat:
      return 0;
    case RoofShape::Skillion:
      return std::clamp(0.25 * short_m, 1.0, 4.0);
    case RoofShape::Mansard:
      return std::clamp(0.4 * short_m, 2.0, 6.0);
    case RoofShape::Dome:
      return std::clamp(radius_m, 1.0, 30.0);
    case RoofShape::Onion:
      return std::clamp(1.5 * radius_m, 1.5, 30.0);
    case RoofShape::Cone:
      return std::clamp(1.5 * radius_m, 1.5, 30.0);
    default:
      return std::clamp(0.5 * short_m, 2.0, 8.0);  // gabled, hipped and relatives
  }
}

std::optional<double> usable(std::optional<double> v, const char* tag, const std::string& where,
                             Diagnostics& diagnostics) {
  if (!v) return v;
  if (std::isfinite(*v) && *v >= 0 && *v <= kMaxHeightM) return v;
  diagnostics.warn("bad-height", where, std::string(tag) + " out of range; ignored");
  return std::nullopt;
}

}  // namespace

std::string_view roofShapeName(RoofShape shape) {
  switch (shape) {
    case RoofShape::Flat:
      return "flat";
    case RoofShape::Gabled:
      return "gabled";
    case RoofShape::Hipped:
      return "hipped";
    case RoofShape::HalfHipped:
      return "half-hipped";
    case RoofShape::Pyramidal:
      return "pyramidal";
    case RoofShape::Skillion:
      return "skillion";
    case RoofShape::Gambrel:
      return "gambrel";
    case RoofShape::Mansard:
      return "mansard";
    case RoofShape::Saltbox:
      return "saltbox";
    case RoofShape::Dome:
      return "dome";
    case RoofShape::Onion:
      return "onion";
    case RoofShape::Round:
      return "round";
    case RoofShape::Cone:
      return "cone";
  }
  return "flat";
}

std::optional<RoofShape> parseRoofShape(std::string_view osm_value) {
  std::string key;
  for (char c : osm_value) {
    if (c == '-' || c == '_' || c == ' ') continue;
    key.push_back(static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c));
  }
  for (const auto& n : kShapeNames) {
    if (n.key == key) return n.shape;
  }
  return std::nullopt;
}

double defaultHeightForType(std::string_view building_type) {
  for (const auto& t : kTypeHeights) {
    if (t.type == building_type) return t.height_m;
  }
  return 9;  // as building=yes
}

BuildingSpec resolveBuildingSpec(const BuildingRecord& record, const std::string& where,
                                 Diagnostics& diagnostics) {
  BuildingSpec spec;
  if (!record.roof_shape.empty()) {
    if (auto shape = parseRoofShape(record.roof_shape)) {
      spec.roof_shape = *shape;
    } else {
      spec.unknown_roof_shape = true;
      diagnostics.warn("unknown-roof-shape", where,
                       "roof:shape=" + record.roof_shape + " is not supported; drawn flat");
    }
  }
  spec.roof_direction_deg = record.roof_direction_deg;
  spec.roof_orientation = record.roof_orientation;

  const auto height = usable(record.height_m, "height", where, diagnostics);
  const auto min_height = usable(record.min_height_m, "min_height", where, diagnostics);
  const auto levels = usable(record.levels, "building:levels", where, diagnostics);
  const auto min_level = usable(record.min_level, "building:min_level", where, diagnostics);
  auto roof_height = usable(record.roof_height_m, "roof:height", where, diagnostics);
  const auto roof_levels = usable(record.roof_levels, "roof:levels", where, diagnostics);

  if (min_height) {
    spec.base_m = *min_height;
  } else if (min_level) {
    spec.base_m = *min_level * kLevelHeightM;
  }
  if (height && *height <= spec.base_m) {
    diagnostics.warn("bad-height", where, "min_height is not below height; min_height ignored");
    spec.base_m = 0;
  }

  // Tagged roof height: roof:height, else roof:levels (0 roof levels says nothing about the
  // roof's height, only that nobody lives in it).
  const bool flat = spec.roof_shape == RoofShape::Flat;
  std::optional<double> roof_tagged;
  if (!flat) {
    if (roof_height) {
      roof_tagged = roof_height;
    } else if (roof_levels && *roof_levels > 0) {
      roof_tagged = *roof_levels * kLevelHeightM;
    }
  }
  const double roof_default = flat ? 0 : defaultRoofHeight(spec.roof_shape, record);

  double roof_m = 0;
  if (height) {
    const double total = *height;
    const double span = total - spec.base_m;
    if (roof_tagged) {
      roof_m = *roof_tagged;
      if (roof_m > span) {
        diagnostics.warn("bad-height", where, "roof height exceeds the building's height; clamped");
        roof_m = span;
      }
    } else {
      roof_m = std::min(roof_default, kMaxRoofShare * span);
    }
    spec.wall_top_m = total - roof_m;
  } else if (levels) {
    spec.wall_top_m = *levels * kLevelHeightM;
    // A part lifted above its level count: read building:levels as the part's own levels.
    if (spec.wall_top_m < spec.base_m) spec.wall_top_m = spec.base_m + *levels * kLevelHeightM;
    roof_m = roof_tagged ? *roof_tagged : roof_default;
  } else {
    double total = defaultHeightForType(record.building_type);
    if (total <= spec.base_m + 1) total = spec.base_m + total;
    double span = total - spec.base_m;
    if (roof_tagged) {
      roof_m = *roof_tagged;
      // A tagged roof is real; grow the default walls rather than squash them.
      if (roof_m > kMaxRoofShare * span) span = roof_m / kMaxRoofShare;
    } else {
      roof_m = std::min(roof_default, kMaxRoofShare * span);
    }
    spec.wall_top_m = spec.base_m + span - roof_m;
  }
  if (!flat && roof_m < kMinWallM) {
    spec.roof_shape = RoofShape::Flat;  // roof:height=0 on a pitched shape: nothing to pitch
    roof_m = 0;
  }
  spec.wall_top_m = std::max(spec.wall_top_m, spec.base_m);
  // Zero-volume results (height=0, building:levels=0 without a roof) get one storey.
  if (spec.wall_top_m + roof_m - spec.base_m < kMinWallM)
    spec.wall_top_m = spec.base_m + kLevelHeightM;
  spec.roof_top_m = spec.wall_top_m + roof_m;

  const double wall_m = spec.wall_top_m - spec.base_m;
  if (levels) {
    spec.levels = static_cast<float>(std::max(0.0, *levels - min_level.value_or(0.0)));
  } else {
    spec.levels = wall_m < kMinWallM
                      ? 0.0f
                      : static_cast<float>(std::max(1.0, std::round(wall_m / kLevelHeightM)));
  }

  const bool has_roof_colour = record.roof_colour.has_value();
  if (record.building_colour) {
    spec.wall_colour = *record.building_colour;
  } else if (auto c = wallMaterialColour(record.building_material)) {
    spec.wall_colour = *c;
  } else {
    spec.wall_colour = pick(kPlaster, record.osm_id, 1);
  }
  if (has_roof_colour) {
    spec.roof_colour = *record.roof_colour;
  } else if (auto c = roofMaterialColour(record.roof_material)) {
    spec.roof_colour = *c;
  } else if (spec.roof_shape == RoofShape::Dome || spec.roof_shape == RoofShape::Onion) {
    spec.roof_colour = pick(kDomeRoof, record.osm_id, 2);
  } else if (pitched(spec.roof_shape)) {
    spec.roof_colour = pick(kPitchedRoof, record.osm_id, 2);
  } else {
    spec.roof_colour = pick(kFlatRoof, record.osm_id, 2);
  }
  return spec;
}

}  // namespace polis
