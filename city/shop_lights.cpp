#include "city/shop_lights.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include <glm/geometric.hpp>

#include "grammar/shop_kinds.hpp"

namespace polis {
namespace {

// Sign lights burn from morning until midnight, whether or not the shop is open.
OpeningHours signHours() {
  OpeningHours hours;
  for (OpeningHours::Day& day : hours.days) {
    day.count = 1;
    day.spans[0] = {6 * 60, 24 * 60};
  }
  return hours;
}

float srgbChannel(uint32_t srgb, int shift) {
  const float c = float((srgb >> shift) & 0xFF) / 255.0f;
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

glm::vec3 signColour(uint32_t kind) {
  const auto kinds = grammar::shopKinds();
  if (kind >= kinds.size()) return glm::vec3(1);
  const uint32_t srgb = kinds[kind].sign_srgb;
  glm::vec3 c(srgbChannel(srgb, 16), srgbChannel(srgb, 8), srgbChannel(srgb, 0));
  // Lit signs glow in their hue; a dark sign still lights its letters.
  const float m = std::max({c.r, c.g, c.b});
  return m > 0.05f ? glm::mix(c / m, glm::vec3(1), 0.3f) : glm::vec3(1);
}

uint64_t recordKey(OsmType type, int64_t id) {
  return (static_cast<uint64_t>(id) << 2) ^ static_cast<uint64_t>(type);
}

}  // namespace

bool mayHaveShopFronts(const BuildingRecord& record) {
  return record.shop_kind != 0 || !record.shops.empty();
}

void addShopLights(const CityMesh& mesh, const std::vector<BuildingRecord>& buildings,
                   const std::string& file_label, LightSet& set, Diagnostics& diagnostics,
                   ShopLightStats* stats) {
  ShopLightStats counts;
  std::unordered_map<uint64_t, const BuildingRecord*> by_id;
  for (const BuildingRecord& record : buildings) by_id.emplace(recordKey(record.osm_type, record.osm_id), &record);

  const int32_t default_hours = int32_t(set.hours.size());
  set.hours.push_back(defaultShopHours());
  const int32_t sign_hours = int32_t(set.hours.size());
  set.hours.push_back(signHours());
  std::unordered_map<std::string, int32_t> parsed;  // opening_hours text -> schedule
  std::unordered_set<int64_t> warned;

  auto hoursOf = [&](const ShopRecord& shop) -> int32_t {
    if (shop.opening_hours.empty()) return default_hours;
    if (const auto it = parsed.find(shop.opening_hours); it != parsed.end()) {
      if (it->second == default_hours && warned.insert(shop.osm_id).second) ++counts.bad_hours;
      return it->second;
    }
    std::string error;
    const std::optional<OpeningHours> hours = parseOpeningHours(shop.opening_hours, &error);
    int32_t index = default_hours;
    if (hours) {
      index = int32_t(set.hours.size());
      set.hours.push_back(*hours);
    } else if (warned.insert(shop.osm_id).second) {
      ++counts.bad_hours;
      diagnostics.warn("bad-opening-hours",
                       file_label + (shop.from_way ? " way " : " node ") + std::to_string(shop.osm_id),
                       "opening_hours=\"" + shop.opening_hours + "\" not understood (" + error +
                           "); lit 08:00-22:00");
    }
    parsed.emplace(shop.opening_hours, index);
    return index;
  };

  for (const FacadeFrame& wall : mesh.facades) {
    const uint32_t kind = wall.attributes.shop_kind;
    if (kind == 0 || wall.base_m > kShopFrontMaxBaseM || wall.width_m < 1.0) continue;
    ++counts.shop_walls;
    int32_t hours = default_hours;
    if (wall.building < mesh.buildings.size()) {
      const BuildingDraw& draw = mesh.buildings[wall.building];
      const auto it = by_id.find(recordKey(draw.osm_type, draw.osm_id));
      if (it != by_id.end()) {
        const glm::dvec2 centre = glm::dvec2(wall.origin) + wall.direction * (wall.width_m * 0.5);
        const ShopRecord* nearest = nullptr;
        double best = 1e18;
        for (const ShopRecord& shop : it->second->shops) {
          if (shop.kind != kind) continue;
          const double d = glm::distance(shop.position, centre);
          if (d < best) best = d, nearest = &shop;
        }
        if (nearest) hours = hoursOf(*nearest);
      }
    }
    counts.with_hours += hours != default_hours;
    const glm::vec3 along(float(wall.direction.x), float(wall.direction.y), 0.0f);
    const glm::vec3 base(wall.origin);
    const int n = std::max(1, int(std::floor(wall.width_m / kShopLightSpacingM)));
    for (int i = 0; i < n; ++i) {
      const float u = float(wall.width_m * (i + 0.5) / n);
      LightSource front;
      front.position = base + along * u + wall.normal * 1.2f + glm::vec3(0, 0, 2.4f);
      front.colour = {1.0f, 0.86f, 0.66f};
      front.intensity = 5;
      front.range_m = 10;
      front.kind = LightKind::ShopFront;
      front.hours = hours;
      front.min_night = 0.15f;
      set.lights.push_back(front);
    }
    LightSource sign;
    sign.position = base + along * float(wall.width_m * 0.5) + wall.normal * 0.5f + glm::vec3(0, 0, 3.6f);
    sign.colour = signColour(kind);
    sign.intensity = 2;
    sign.range_m = 6;
    sign.kind = LightKind::Sign;
    sign.hours = sign_hours;
    sign.min_night = 0.15f;
    set.lights.push_back(sign);
  }
  if (stats) *stats = counts;
}

}  // namespace polis
