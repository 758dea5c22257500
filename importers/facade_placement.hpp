#pragma once
// Puts facade hints found in OSM onto the buildings that are finally drawn: entrances and use
// hints of outlines replaced by parts onto those parts, shop points into the footprints that
// contain them. Pure geometry on records (local frame, metres); no osmium.
#include <cstddef>
#include <vector>

#include "importers/building_record.hpp"

namespace polis {

// An outline's entrance goes to the part whose wall is nearest, if that wall is within this:
// parts are traced along the outline's walls, rarely more than a few centimetres off.
inline constexpr double kEntrancePartWallM = 0.5;
// A shop point this close outside a footprint still belongs to it (nodes placed on the wall).
inline constexpr double kShopFootprintToleranceM = 0.3;

// For each outline in `outlines` (removed because parts replace it): its entrances are appended
// to the part in `buildings` with the nearest wall within kEntrancePartWallM (skipped when that
// part already has the node); parts whose interior point lies in the outline take its
// building_use, amenity and religion where their own are empty, its building_type as
// outline_type, and, when they stand on the ground (no min_height / min_level above 0), its
// shop_kind where theirs is 0. Returns the number of entrances moved.
std::size_t inheritFromReplacedOutlines(const std::vector<BuildingRecord>& outlines,
                                        std::vector<BuildingRecord>& buildings);

// Appends each shop to the `shops` of the one building whose footprint contains it (within
// kShopFootprintToleranceM): the lowest-standing one where several overlap (shop fronts are on
// the ground floor), then the smallest. Uses a uniform grid over the shops that each building
// looks up with its box: O(buildings + shops) for city extracts. Returns the number placed.
std::size_t placeShops(const std::vector<ShopRecord>& shops,
                       std::vector<BuildingRecord>& buildings);

}  // namespace polis
