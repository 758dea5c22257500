#pragma once
// libosmium handler collecting what facades need from OSM in the importer's second pass:
// entrance=* / door=* nodes, shop=* and shop-front amenity=* nodes and small areas, and the
// use tags of building areas. Internal to the OSM importer; needs libosmium headers.
//
// Nodes come before ways in OSM files (and the way's geometry needs its node locations
// anyway), so tagged entrance nodes are remembered by id in node() and looked up when a
// building area's rings are seen in area(). Positions stay in WGS84 until finish().
#include <cstdint>
#include <optional>
#include <osmium/handler.hpp>
#include <osmium/osm/area.hpp>
#include <osmium/osm/node.hpp>
#include <osmium/osm/way.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "importers/building_record.hpp"
#include "importers/facade_counts.hpp"
#include "importers/local_frame.hpp"

namespace polis {

// entrance=* value -> kind; nullopt for "no" and empty values (not a door).
std::optional<EntranceKind> entranceKindFromOsm(std::string_view value);

struct FacadeTagValues;

class OsmFacadeHandler : public osmium::handler::Handler {
 public:
  void node(const osmium::Node& node);
  // Closed ways with shop tags that are not buildings (small shop areas) become shop points.
  void way(const osmium::Way& way);
  // Building areas (ways and multipolygons): entrance nodes on any ring, own shop and use tags.
  void area(const osmium::Area& area);

  // Attaches what was collected to `buildings` (kept) and `replaced_outlines` (outlines removed
  // because parts replace them), moves the outlines' hints onto their parts, places shop points
  // and fills `counts`. `frame` must be the frame the building rings were converted with.
  // Clears the collected data.
  void finish(const LocalFrame& frame, std::vector<BuildingRecord>& buildings,
              std::vector<BuildingRecord>& replaced_outlines, FacadeTagCounts& counts);

 private:
  struct GeoEntrance {
    int64_t node_id;
    double lat_deg, lon_deg;
    EntranceKind kind;
  };
  struct GeoShop {
    double lat_deg, lon_deg;
    uint32_t kind;
    int64_t osm_id;
    bool from_way;
    std::string opening_hours;  // raw opening_hours=*, empty when untagged
  };
  // Hints of one building area. Few buildings have any, so they live in flat arrays: one
  // allocation each instead of one per building.
  struct AreaHints {
    uint64_t area_key = 0;                            // key(from_way, osm id)
    uint32_t first_entrance = 0, entrance_count = 0;  // into m_hint_entrances
    uint32_t shop_kind = 0;
    std::string building_use, amenity, religion;
  };
  static uint64_t key(bool from_way, int64_t id);
  static uint64_t filterBit(uint64_t value);
  static bool testBit(const std::vector<uint64_t>& filter, uint64_t value);
  static void setBit(std::vector<uint64_t>& filter, uint64_t value);
  const GeoEntrance* findEntrance(int64_t node_id);
  void collectEntrances(const osmium::NodeRefList& ring, AreaHints& hints);
  void keepHints(const FacadeTagValues& values, AreaHints&& hints);

  // Bloom-like filters of 2^17 bits (16 KiB, cache resident): a few percent false positives
  // for the 10,000 entrance nodes or building hints of a city, and nearly every ring node and
  // building answered without a search.
  static constexpr int kFilterBits = 17;
  std::vector<GeoEntrance> m_entrances;  // file order: by id when the file is sorted
  bool m_entrances_sorted = true;
  std::vector<uint64_t> m_entrance_filter;  // by node id
  std::vector<int64_t> m_hint_entrances;    // entrance node ids of the hints, ring order
  std::vector<GeoShop> m_shops;
  std::vector<AreaHints> m_hints;
  std::vector<uint64_t> m_hint_filter;  // by area key
};

}  // namespace polis
