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
};

enum class OsmType : uint8_t { Way, Relation };

enum class RoofOrientation : uint8_t { Unspecified, Along, Across };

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
};

}  // namespace polis
