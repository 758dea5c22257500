#pragma once
// Land use, natural and leisure areas and waterway lines as typed records in the scene's local
// east-north-up frame (metres, double). Produced by the OSM importer, drawn by
// city/ground_layers as ground polygons.
#include <cstdint>
#include <glm/vec2.hpp>
#include <vector>

#include "importers/building_record.hpp"

namespace polis {

// What an area is on the ground; several OSM tags map to one kind (see areaKindOf in
// importers/street_tags.hpp for the table).
enum class AreaKind : uint8_t {
  Residential,  // landuse=residential: a subtle tint, the lowest of all
  Commercial,   // landuse=commercial / retail
  Industrial,   // landuse=industrial
  Railway,      // landuse=railway
  Farmland,     // landuse=farmland / farmyard / orchard / vineyard
  Meadow,       // landuse=meadow, natural=grassland
  Grass,        // landuse=grass / village_green, leisure=garden
  Park,         // leisure=park / playground / recreation_ground(landuse)
  Cemetery,     // landuse=cemetery, amenity=grave_yard
  Allotments,   // landuse=allotments
  Forest,       // landuse=forest, natural=wood
  Scrub,        // natural=scrub / heath
  Sand,         // natural=sand / beach
  Bare,         // landuse=construction / brownfield, natural=bare_rock
  Pitch,        // leisure=pitch / track
  Parking,      // amenity=parking (surface lots), area:highway of parking lots
  Pedestrian,   // highway=pedestrian + area=yes, area:highway=pedestrian / footway
  RoadArea,     // area:highway=<road class>: the exact carriageway outline
  Water,        // natural=water, waterway=riverbank, landuse=basin / reservoir, water=*
};

struct AreaRecord {
  OsmType osm_type = OsmType::Way;
  int64_t osm_id = 0;
  AreaKind kind = AreaKind::Grass;
  std::vector<Polygon> polygons;  // outer rings counter-clockwise, holes clockwise
};

enum class WaterwayKind : uint8_t { River, Stream, Canal, Ditch, Drain };

struct WaterwayRecord {
  int64_t osm_id = 0;
  WaterwayKind kind = WaterwayKind::Stream;
  std::vector<glm::dvec2> points;  // centreline, local metres, >= 2
  double width_m = 0;              // from width=*, else by kind; always > 0
  bool tunnel = false;             // tunnel=culvert etc.: not drawn
};

// A natural=coastline way: land on its left, sea on its right (OSM's rule). Ways are pieces of
// longer coastlines; city/coastline joins them end to end by node id.
struct CoastlineRecord {
  int64_t osm_id = 0;
  int64_t first_node = 0;  // OSM ids of the end nodes (equal for a closed island way)
  int64_t last_node = 0;
  std::vector<glm::dvec2> points;  // local metres, >= 2, in the way's node order
};

}  // namespace polis
