#pragma once
// OSM-derived facade attributes (grammar/facade_attributes.hpp) for a building's walls:
// storeys, seed, building class, wall material, and which walls carry entrances and shop
// fronts. Pure functions of the record, its resolved spec and the walls built from it.
#include <cstdint>
#include <span>

#include "city/building_spec.hpp"
#include "city/city_mesh.hpp"
#include "grammar/facade_attributes.hpp"
#include "importers/building_record.hpp"

namespace polis {

// Storey height for facades when building:levels is untagged (a little above building_spec's
// 3 m: ground floors and old town storeys are taller, so fewer, taller rows of windows).
inline constexpr double kFacadeLevelHeightM = 3.2;
// An entrance node farther than this from every wall is not drawn (a gate in a fence).
inline constexpr double kEntranceWallDistanceM = 0.75;
// shop=* on the building puts shop fronts on walls at least this long (not on corner stubs).
inline constexpr double kShopFrontMinWallM = 3.0;

// building=*, building:use, shop, amenity, religion (and, for parts, the replaced outline's
// building=*) -> class. Churches first (church, chapel, cathedral, ... or
// amenity=place_of_worship), then retail for any shop in or on the building, then the
// building=* value, building:use, amenity, the outline's building=*; Other when nothing fits.
grammar::BuildingClass classifyBuilding(const BuildingRecord& record);

// Stable across imports and platforms: a hash of the OSM type and id.
uint32_t facadeSeed(OsmType type, int64_t osm_id);

// Storeys on the walls: building:levels - building:min_level (roof:levels are in the roof, not
// on the walls; a part whose min_level is not below its levels counts its levels as its own);
// untagged: wall_height_m / kFacadeLevelHeightM rounded. Always >= 1.
float facadeLevels(const BuildingRecord& record, double wall_height_m);

// What every wall of the building shares: height, levels, seed, class, material. width_m,
// shop_kind and the entrances are left for the walls (0 / none).
grammar::FacadeAttributes buildingFacadeAttributes(const BuildingRecord& record,
                                                   const BuildingSpec& spec);

// Sets entrances and shop kinds on `walls`, all the FacadeFrames of one building (origin and
// direction in the local frame, as the record's entrances and shops; any z).
//  - Each entrance goes to the one nearest wall if that is within kEntranceWallDistanceM (the
//    longer wall where two meet at the entrance node); u = its projection along the wall,
//    clamped to [0, width]. A wall keeps at most kMaxEntrancesPerFacade, main ones first,
//    sorted by u; bit i of entrance_main_mask marks entrance=main.
//  - Each shop puts its kind on the street-side wall(s) nearest to it (walls facing a
//    courtyard of the building only when it has no others); the nearest shop wins a wall.
//  - record.shop_kind (shop=* on the building) goes on every other street-side wall at least
//    kShopFrontMinWallM long.
void placeEntrancesAndShops(const BuildingRecord& record, std::span<FacadeFrame> walls);

}  // namespace polis
