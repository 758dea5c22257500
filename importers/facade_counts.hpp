#pragma once
// What the OSM import found of the facade tags (entrances, shops) and how much of it reached a
// building. Filled by importers/osm_facade_tags.cpp, printed by importSummary.
#include <cstddef>
#include <string>

namespace polis {

struct FacadeTagCounts {
  std::size_t entrance_nodes = 0;          // entrance=* / door=* nodes (values other than "no")
  std::size_t entrances_on_buildings = 0;  // of those, on a ring of a kept building or part
  std::size_t buildings_with_entrances = 0;
  std::size_t entrances_moved_to_parts = 0;  // from replaced outlines onto a part's wall
  std::size_t shop_points = 0;               // shop / shop-front amenity nodes and small areas
  std::size_t shops_in_buildings = 0;        // of those, inside a kept building's footprint
  std::size_t buildings_with_shop_tag = 0;   // shop=* or shop-front amenity=* on the building
  std::size_t buildings_with_shops = 0;      // either of the two
};

// One line, e.g. "facades: entrances 7650 of 8208 nodes on 5400 buildings; shops 1200 of
// 1700 in buildings, 340 buildings tagged shop, 1300 with a shop\n".
std::string facadeSummary(const FacadeTagCounts& counts);

}  // namespace polis
