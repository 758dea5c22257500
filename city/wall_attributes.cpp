// OSM tags and footprint geometry -> the attributes facade grammars read per wall.
#include "city/wall_attributes.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "city/footprint.hpp"

namespace polis {
namespace {

using grammar::BuildingClass;

constexpr double kMinWallM = 0.01;  // as building_spec: lower walls are not drawn
// Walls this close to the nearest one count as equally near (both sides of a corner node).
constexpr double kNearTieM = 1e-3;
// How far outside a wall to look whether it faces the building's own courtyard.
constexpr double kOutsideProbeM = 0.05;

struct ClassEntry {
  std::string_view value;
  BuildingClass building_class;
};

// building=* and building:use=* values. Unlisted values ("yes", "roof", "construction", ...)
// say nothing about the facade and fall through to the next hint.
constexpr ClassEntry kTypeClasses[] = {
    {"house", BuildingClass::Residential},
    {"detached", BuildingClass::Residential},
    {"semidetached_house", BuildingClass::Residential},
    {"terrace", BuildingClass::Residential},
    {"apartments", BuildingClass::Residential},
    {"residential", BuildingClass::Residential},
    {"dormitory", BuildingClass::Residential},
    {"bungalow", BuildingClass::Residential},
    {"farm", BuildingClass::Residential},
    {"static_caravan", BuildingClass::Residential},
    {"houseboat", BuildingClass::Residential},
    {"commercial", BuildingClass::Commercial},
    {"mixed_use", BuildingClass::Commercial},
    {"retail", BuildingClass::Retail},
    {"supermarket", BuildingClass::Retail},
    {"kiosk", BuildingClass::Retail},
    {"shop", BuildingClass::Retail},
    {"department_store", BuildingClass::Retail},
    {"office", BuildingClass::Office},
    {"government", BuildingClass::Office},
    {"bank", BuildingClass::Office},
    {"industrial", BuildingClass::Industrial},
    {"warehouse", BuildingClass::Industrial},
    {"factory", BuildingClass::Industrial},
    {"manufacture", BuildingClass::Industrial},
    {"hangar", BuildingClass::Industrial},
    {"garage", BuildingClass::Garage},
    {"garages", BuildingClass::Garage},
    {"carport", BuildingClass::Garage},
    {"parking", BuildingClass::Garage},
    {"shed", BuildingClass::Shed},
    {"hut", BuildingClass::Shed},
    {"cabin", BuildingClass::Shed},
    {"barn", BuildingClass::Shed},
    {"farm_auxiliary", BuildingClass::Shed},
    {"greenhouse", BuildingClass::Shed},
    {"stable", BuildingClass::Shed},
    {"cowshed", BuildingClass::Shed},
    {"sty", BuildingClass::Shed},
    {"allotment_house", BuildingClass::Shed},
    {"boathouse", BuildingClass::Shed},
    {"school", BuildingClass::Public},
    {"university", BuildingClass::Public},
    {"college", BuildingClass::Public},
    {"education", BuildingClass::Public},
    {"kindergarten", BuildingClass::Public},
    {"hospital", BuildingClass::Public},
    {"civic", BuildingClass::Public},
    {"public", BuildingClass::Public},
    {"train_station", BuildingClass::Public},
    {"transportation", BuildingClass::Public},
    {"hotel", BuildingClass::Public},
    {"museum", BuildingClass::Public},
    {"library", BuildingClass::Public},
    {"fire_station", BuildingClass::Public},
    {"townhall", BuildingClass::Public},
    {"sports_hall", BuildingClass::Public},
    {"stadium", BuildingClass::Public},
};

// amenity=* on a building without a telling building=* value.
constexpr ClassEntry kAmenityClasses[] = {
    {"school", BuildingClass::Public},       {"university", BuildingClass::Public},
    {"college", BuildingClass::Public},      {"kindergarten", BuildingClass::Public},
    {"hospital", BuildingClass::Public},     {"clinic", BuildingClass::Public},
    {"library", BuildingClass::Public},      {"townhall", BuildingClass::Public},
    {"courthouse", BuildingClass::Public},   {"police", BuildingClass::Public},
    {"fire_station", BuildingClass::Public}, {"theatre", BuildingClass::Public},
    {"cinema", BuildingClass::Public},       {"community_centre", BuildingClass::Public},
    {"arts_centre", BuildingClass::Public},  {"post_office", BuildingClass::Public},
    {"parking", BuildingClass::Garage},      {"bicycle_parking", BuildingClass::Garage},
    {"marketplace", BuildingClass::Retail},
};

constexpr std::string_view kWorshipTypes[] = {"church", "chapel",    "cathedral",
                                              "mosque", "synagogue", "temple",
                                              "shrine", "monastery", "basilica"};

std::optional<BuildingClass> lookup(std::span<const ClassEntry> table, std::string_view value) {
  for (const ClassEntry& e : table)
    if (e.value == value) return e.building_class;
  return std::nullopt;
}

bool isWorship(std::string_view type) {
  return std::find(std::begin(kWorshipTypes), std::end(kWorshipTypes), type) !=
         std::end(kWorshipTypes);
}

bool isGeneric(std::string_view type) { return type.empty() || type == "yes"; }

uint64_t splitMix(uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

struct WallLine {
  glm::dvec2 a, dir;
  double width;
  double distance(glm::dvec2 p) const {
    const double t = std::clamp(glm::dot(p - a, dir), 0.0, width);
    return glm::length(p - (a + t * dir));
  }
  double u(glm::dvec2 p) const { return std::clamp(glm::dot(p - a, dir), 0.0, width); }
};

// Index of the wall nearest `p` among the `allowed` ones; ties go to the
// longer wall. Returns walls.size() when there are none.
std::size_t nearestWall(const std::vector<WallLine>& walls, const std::vector<bool>& allowed,
                        glm::dvec2 p, double* distance) {
  std::size_t best = walls.size();
  double best_d = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < walls.size(); ++i) {
    if (!allowed[i]) continue;
    const double d = walls[i].distance(p);
    if (best == walls.size() || d < best_d - kNearTieM ||
        (d <= best_d + kNearTieM && walls[i].width > walls[best].width)) {
      best = i;
      best_d = std::min(best_d, d);
    }
  }
  *distance = best_d;
  return best;
}

// True for walls whose outside lies inside one of the building's own outer rings: the walls
// of its courtyards, which never face a street.
bool facesCourtyard(const BuildingRecord& record, const WallLine& wall) {
  const glm::dvec2 mid = wall.a + 0.5 * wall.width * wall.dir;
  const glm::dvec2 outside = mid + kOutsideProbeM * glm::dvec2(wall.dir.y, -wall.dir.x);
  return std::any_of(record.polygons.begin(), record.polygons.end(), [&](const Polygon& p) {
    return p.outer.size() >= 3 && footprint::pointInRing(p.outer, outside);
  });
}

void placeEntrances(const BuildingRecord& record, const std::vector<WallLine>& lines,
                    std::span<FacadeFrame> walls) {
  struct Placed {
    float u;
    bool main;
  };
  std::vector<std::vector<Placed>> per_wall(walls.size());
  const std::vector<bool> all(walls.size(), true);
  for (const EntranceRecord& e : record.entrances) {
    double d = 0;
    const std::size_t w = nearestWall(lines, all, e.position, &d);
    if (w == walls.size() || d >= kEntranceWallDistanceM) continue;
    per_wall[w].push_back(
        {static_cast<float>(lines[w].u(e.position)), e.kind == EntranceKind::Main});
  }
  for (std::size_t w = 0; w < walls.size(); ++w) {
    auto& placed = per_wall[w];
    if (placed.empty()) continue;
    // Too many doors for the facade: the main ones matter most, then the first along the wall.
    std::stable_sort(placed.begin(), placed.end(), [](const Placed& x, const Placed& y) {
      return x.main != y.main ? x.main : x.u < y.u;
    });
    placed.resize(std::min<std::size_t>(placed.size(), grammar::kMaxEntrancesPerFacade));
    std::sort(placed.begin(), placed.end(),
              [](const Placed& x, const Placed& y) { return x.u < y.u; });
    grammar::FacadeAttributes& a = walls[w].attributes;
    a.entrance_count = static_cast<uint32_t>(placed.size());
    a.entrance_main_mask = 0;
    for (std::size_t i = 0; i < placed.size(); ++i) {
      a.entrance_u[i] = placed[i].u;
      if (placed[i].main) a.entrance_main_mask |= 1u << i;
    }
  }
}

void placeShops(const BuildingRecord& record, const std::vector<WallLine>& lines,
                std::span<FacadeFrame> walls) {
  std::vector<bool> street(walls.size());
  bool any_street = false;
  for (std::size_t w = 0; w < walls.size(); ++w)
    any_street |= street[w] = !facesCourtyard(record, lines[w]);
  if (!any_street) street.assign(walls.size(), true);

  std::vector<double> shop_distance(walls.size(), std::numeric_limits<double>::max());
  for (const ShopRecord& shop : record.shops) {
    double nearest = 0;
    if (nearestWall(lines, street, shop.position, &nearest) == walls.size()) continue;
    for (std::size_t w = 0; w < walls.size(); ++w) {
      if (!street[w]) continue;
      const double d = lines[w].distance(shop.position);
      // Every wall as near as the nearest (a shop node in a corner fronts both streets).
      if (d > nearest + kNearTieM || d >= shop_distance[w]) continue;
      shop_distance[w] = d;
      walls[w].attributes.shop_kind = shop.kind;
    }
  }
  if (record.shop_kind == 0) return;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    if (street[w] && walls[w].attributes.shop_kind == 0 && lines[w].width >= kShopFrontMinWallM)
      walls[w].attributes.shop_kind = record.shop_kind;
  }
}

}  // namespace

grammar::BuildingClass classifyBuilding(const BuildingRecord& record) {
  const std::string_view type = record.building_type;
  if (isWorship(type) || record.amenity == "place_of_worship" ||
      (record.is_part && isGeneric(type) && isWorship(record.outline_type))) {
    return BuildingClass::Church;
  }
  // A religion tag alone marks a worship building only when nothing else says what it is.
  if (!record.religion.empty() && isGeneric(type) && record.amenity.empty() &&
      record.building_use.empty() && record.outline_type.empty()) {
    return BuildingClass::Church;
  }
  if (record.shop_kind != 0 || !record.shops.empty()) return BuildingClass::Retail;
  if (auto c = lookup(kTypeClasses, type)) return *c;
  if (auto c = lookup(kTypeClasses, record.building_use)) return *c;
  if (auto c = lookup(kAmenityClasses, record.amenity)) return *c;
  if (auto c = lookup(kTypeClasses, record.outline_type)) return *c;
  return BuildingClass::Other;
}

uint32_t facadeSeed(OsmType type, int64_t osm_id) {
  const uint64_t h = splitMix(static_cast<uint64_t>(osm_id) * 2 + (type == OsmType::Relation));
  return static_cast<uint32_t>(h ^ (h >> 32));
}

float facadeLevels(const BuildingRecord& record, double wall_height_m) {
  if (record.levels && std::isfinite(*record.levels) && *record.levels > 0) {
    double levels = *record.levels - record.min_level.value_or(0.0);
    if (levels <= 0) levels = *record.levels;
    return static_cast<float>(std::max(1.0, levels));
  }
  if (!std::isfinite(wall_height_m) || wall_height_m < kMinWallM) return 1.0f;
  return static_cast<float>(std::max(1.0, std::round(wall_height_m / kFacadeLevelHeightM)));
}

grammar::FacadeAttributes buildingFacadeAttributes(const BuildingRecord& record,
                                                   const BuildingSpec& spec) {
  grammar::FacadeAttributes a;
  const double height = spec.wall_top_m - spec.base_m;
  a.height_m = static_cast<float>(height);
  a.levels = facadeLevels(record, height);
  a.seed = facadeSeed(record.osm_type, record.osm_id);
  a.building_class = classifyBuilding(record);
  a.material = grammar::wallMaterialFromOsm(record.building_material);
  a.heritage = record.heritage ? 1u : 0u;
  return a;
}

void placeEntrancesAndShops(const BuildingRecord& record, std::span<FacadeFrame> walls) {
  if (walls.empty() || (record.entrances.empty() && record.shops.empty() && record.shop_kind == 0))
    return;
  std::vector<WallLine> lines;
  lines.reserve(walls.size());
  for (const FacadeFrame& f : walls) {
    lines.push_back({glm::dvec2(f.origin.x, f.origin.y), f.direction, f.width_m});
  }
  placeEntrances(record, lines, walls);
  placeShops(record, lines, walls);
}

}  // namespace polis
