#pragma once
// A building's resolved shape parameters: every tag turned into a number or enum, defaults
// applied, absurd values rejected with a warning. Pure function of the record.
#include <optional>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include "importers/building_record.hpp"
#include "importers/diagnostics.hpp"

namespace polis {

enum class RoofShape : uint8_t {
  Flat, Gabled, Hipped, HalfHipped, Pyramidal, Skillion, Gambrel, Mansard, Saltbox,
  Dome, Onion, Round, Cone
};
inline constexpr int kRoofShapeCount = 13;

std::string_view roofShapeName(RoofShape shape);
// OSM roof:shape value -> shape; std::nullopt for unknown values (caller falls back to flat).
std::optional<RoofShape> parseRoofShape(std::string_view osm_value);

inline constexpr double kLevelHeightM = 3.0;  // storey height used for levels -> metres

struct BuildingSpec {
  double base_m = 0;         // bottom of the walls above ground (min_height / min_level)
  double wall_top_m = 0;     // eaves height above ground
  double roof_top_m = 0;     // ridge / apex height above ground (== wall_top_m when flat)
  RoofShape roof_shape = RoofShape::Flat;
  std::optional<double> roof_direction_deg;  // compass direction the roof slope faces
  RoofOrientation roof_orientation = RoofOrientation::Unspecified;
  glm::vec3 wall_colour{0.8f};  // linear RGB
  glm::vec3 roof_colour{0.5f};  // linear RGB
  float levels = 0;             // floors between base and eaves (for facades)
  bool unknown_roof_shape = false;  // tagged shape not supported: drawn flat, counted
};

// `where` names the element in warnings, e.g. "aachen.osm.pbf way 4711".
BuildingSpec resolveBuildingSpec(const BuildingRecord& record, const std::string& where,
                                 Diagnostics& diagnostics);

// Default height by building type when neither height nor levels is tagged.
double defaultHeightForType(std::string_view building_type);

}  // namespace polis
