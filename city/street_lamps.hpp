#pragma once
// Street lamps as lights: one or more heads per mapped highway=street_lamp (lamp_mount,
// light:count, light:colour, light:direction, height), and lamps generated along lit roads
// that have none mapped. Pure functions of the records; no Vulkan.
#include <array>
#include <cstddef>
#include <vector>

#include "city/light_sources.hpp"
#include "city/street_furniture.hpp"
#include "city/vegetation.hpp"
#include "importers/furniture_record.hpp"
#include "importers/street_record.hpp"

namespace polis {

// How a class of road is lit when lamps are generated for it.
struct RoadLighting {
  bool lit_by_default = false;  // lit when untagged (lit=yes always lights, lit=no never)
  double spacing_m = 35;        // between lamps along the way (each side)
  double height_m = 6;          // lamp head above the ground
};
RoadLighting roadLighting(RoadClass road_class);

// Roads at least this wide get lamps on both sides, narrower ones on their right side.
inline constexpr double kBothSidesWidthM = 10;
// A generated lamp is dropped when a mapped lamp (or one generated before it) stands closer
// than this share of its spacing: mapped lamps cover their street.
inline constexpr double kLampCoverShare = 0.75;

struct StreetLampStats {
  std::size_t mapped_heads = 0;      // lights from mapped lamps
  std::size_t generated = 0;         // lamps generated
  std::size_t suppressed = 0;        // generated positions dropped near an existing lamp
  std::size_t lit_ways = 0;          // ways that got lamps generated or were covered
  std::size_t unlit_ways = 0;        // lit=no or unlit by class
};

// The lights of mapped lamps. `instances` are placeFurniture's output for `records` (same
// order, one per record); `lamp_style` the style it used for street lamps (height: the model's
// head height when the lamp has no height=*; yaw_deg: to recover the road-facing direction).
// `head_records`, when given, receives each light's index into `records`.
std::vector<LightSource> mappedLampLights(const std::vector<FurnitureRecord>& records,
                                          const std::vector<FurnitureInstance>& instances,
                                          const FurnitureStyle& lamp_style,
                                          StreetLampStats* stats = nullptr,
                                          std::vector<std::size_t>* head_records = nullptr);

// Lamps along every lit street way (not tunnels or bridges, whose deck is not the ground),
// spaced per roadLighting, set back to the carriageway's edge, except where a light in
// `existing` (mapped lamps) already stands within kLampCoverShare of the spacing.
std::vector<LightSource> generateRoadLamps(const std::vector<StreetWay>& streets,
                                           const std::vector<StreetNode>& nodes,
                                           const std::vector<LightSource>& existing,
                                           const GroundHeightFn& ground_height,
                                           StreetLampStats* stats = nullptr);

// The light of one street lamp head: a downward spot, warm white unless coloured.
LightSource streetLampHead(glm::vec3 position, glm::vec3 direction, LightKind kind);

}  // namespace polis
