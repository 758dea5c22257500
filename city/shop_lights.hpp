#pragma once
// Shop fronts and their signs as lights: every ground-floor wall that carries a shop kind
// (city/wall_attributes.hpp) gets warm light in front of its shop window and a light in the
// sign's colour above it, switched by the shop's opening_hours (city/opening_hours.hpp).
#include <cstddef>
#include <string>
#include <vector>

#include "city/city_mesh.hpp"
#include "city/light_sources.hpp"
#include "importers/building_record.hpp"
#include "importers/diagnostics.hpp"

namespace polis {

// One shop-front light per this much wall (at least one per wall).
inline constexpr double kShopLightSpacingM = 8;
// Walls starting higher than this above the ground have no shop front at street level.
inline constexpr double kShopFrontMaxBaseM = 1.0;

struct ShopLightStats {
  std::size_t shop_walls = 0;
  std::size_t with_hours = 0;    // walls whose shop has a readable opening_hours
  std::size_t bad_hours = 0;     // opening_hours not understood: defaultShopHours(), warned
};

// Whether addShopLights can find walls of this building: only buildings with shops or a shop
// kind get shop walls (placeEntrancesAndShops), so a partial city mesh that holds at least these
// buildings gives the same shop lights as the whole city's.
bool mayHaveShopFronts(const BuildingRecord& record);

// Appends the lights to `set` (and their schedules to set.hours). `buildings` are the records
// the mesh was built from (matched by OSM type and id); a wall's shop is the nearest of its
// building's ShopRecords of the wall's kind. Unreadable opening_hours warn "bad-opening-hours"
// naming `file_label` and the shop's OSM id, once per shop.
void addShopLights(const CityMesh& mesh, const std::vector<BuildingRecord>& buildings,
                   const std::string& file_label, LightSet& set, Diagnostics& diagnostics,
                   ShopLightStats* stats = nullptr);

}  // namespace polis
