#pragma once
// Typed building records in the scene's local east-north-up frame (metres, double).
// Produced by the OSM importer, consumed by city/ generation. Tags are already parsed:
// an absent or unusable value is std::nullopt (the importer warned about unusable ones).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace polis {

// A closed ring without the repeated closing point. Outer rings are counter-clockwise,
// inner rings (holes) clockwise, seen from above (x east, y north).
using Ring = std::vector<glm::dvec2>;

struct Polygon {
  Ring outer;
  std::vector<Ring> holes;
  bool operator==(const Polygon&) const = default;
};

enum class OsmType : uint8_t { Way, Relation };

enum class RoofOrientation : uint8_t { Unspecified, Along, Across };

enum class EntranceKind : uint8_t { Main, Service, Other };

// A door in the building's wall: an entrance=* node (or door=* without entrance=*) that is a
// vertex of one of the building's rings, or of the outline it replaces (then moved onto this
// part's nearest wall).
struct EntranceRecord {
  glm::dvec2 position{0};  // local frame, metres: the node's location
  EntranceKind kind = EntranceKind::Other;  // main; service (service, emergency, garage, ...); other
  int64_t osm_node_id = 0;
  bool operator==(const EntranceRecord&) const = default;
};

// A shop inside the footprint: a shop=* or shop-front amenity=* node, or the centre of a small
// closed way with such tags that is not itself a building.
struct ShopRecord {
  glm::dvec2 position{0};  // local frame, metres
  uint32_t kind = 0;       // shop kind id from grammar/shop_kinds.hpp, >= 1
  int64_t osm_id = 0;
  bool from_way = false;   // osm_id names a way (small shop area), else a node
  std::string opening_hours;  // raw opening_hours=* (city/opening_hours.hpp parses it)
  bool operator==(const ShopRecord&) const = default;
};

struct BuildingRecord {
  OsmType osm_type = OsmType::Way;
  int64_t osm_id = 0;
  bool is_part = false;  // building:part=* (Simple 3D Buildings), even if also building=*;
                         // parts replace their outline

  std::vector<Polygon> polygons;  // one for a way, one or more for a multipolygon

  std::string building_type;  // value of building=* or building:part=*, e.g. "yes", "house"
  std::optional<double> height_m;
  std::optional<double> min_height_m;
  std::optional<double> levels;
  std::optional<double> min_level;
  std::optional<double> roof_levels;
  std::optional<double> roof_height_m;
  std::optional<double> roof_direction_deg;  // compass degrees, 0 = north, clockwise
  RoofOrientation roof_orientation = RoofOrientation::Unspecified;
  std::string roof_shape;  // lower-case OSM value, empty when untagged
  std::optional<glm::vec3> building_colour;  // linear RGB in [0,1]
  std::optional<glm::vec3> roof_colour;      // linear RGB in [0,1]
  std::string building_material;
  std::string roof_material;
  // heritage=* or historic=* other than "no": a listed or historic building (grammars read it
  // as `heritage`).
  bool heritage = false;

  // Facade hints (importers/osm_facade_tags.hpp). A part without its own use hints takes those
  // of the outline it replaces, and that outline's building=* value as `outline_type`.
  std::string building_use;  // building:use=*
  std::string amenity;       // amenity=*
  std::string religion;      // religion=*
  std::string outline_type;  // parts only: building=* of the replaced outline, else empty
  // Shop kind (grammar/shop_kinds.hpp) of shop=* or a shop-front amenity=* on the building
  // itself, 0 when none: then every street wall is a shop front. Inherited by ground-level
  // parts of a replaced outline.
  uint32_t shop_kind = 0;
  std::vector<ShopRecord> shops;          // shops inside the footprint, in file order
  std::vector<EntranceRecord> entrances;  // unique node ids, in ring order

  // Every field: a tiled city regenerates a tile whose records differ in anything at all.
  bool operator==(const BuildingRecord&) const = default;
};

}  // namespace polis
