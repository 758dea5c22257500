#pragma once
// Street furniture mapped as OSM nodes (lamps, signals, benches, post boxes, phones, waste
// baskets, bollards, hydrants, bus stops) as records in the local frame. city/street_furniture
// places and orients them; the catalogue (city/furniture_catalogue.hpp) picks their models.
#include <array>
#include <cstddef>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "importers/street_record.hpp"

namespace polis {

enum class FurnitureKind : uint8_t {
  StreetLamp,      // highway=street_lamp
  TrafficSignals,  // highway=traffic_signals
  Bench,           // amenity=bench
  PostBox,         // amenity=post_box
  Telephone,       // amenity=telephone
  WasteBasket,     // amenity=waste_basket
  Bollard,         // barrier=bollard
  FireHydrant,     // emergency=fire_hydrant
  BusStop,         // highway=bus_stop without a shelter: the sign
  BusShelter,      // highway=bus_stop with shelter=yes
};
inline constexpr std::size_t kFurnitureKindCount = 10;

// Catalogue keys, indexed by FurnitureKind: "street_lamp", "bench", ...
extern const std::array<std::string_view, kFurnitureKindCount> kFurnitureKindNames;

// lamp_mount=* of a street lamp: where its head sits relative to its foot.
enum class LampMount : uint8_t {
  Unknown,         // untagged or unlisted: a straight mast
  StraightMast,    // straight_mast, cast_steel_mast, mast
  BentMast,        // bent_mast: the head reaches over the road
  Wall,            // wall, wall_mounted
  SuspensionWire,  // suspension_wire: over the middle of the street
  Ground,          // ground: a light shining up
  PowerPole,       // power_pole, pole
};

// The tags of a highway=street_lamp node the lights read; raw where the city interprets them.
struct LampTags {
  LampMount mount = LampMount::Unknown;
  uint8_t light_count = 1;               // light:count=*, clamped to [1, 8]
  std::optional<glm::vec3> colour;       // light:colour=* (CSS names, #rrggbb): linear RGB
  std::optional<float> direction_deg;    // light:direction=*: compass degrees the light faces
  std::optional<float> height_m;         // height=*: of the head above the ground
  std::string lit;                       // light:lit=*, raw (city/lamp_schedule.hpp reads it)
  bool operator==(const LampTags&) const = default;
};

// lamp_mount=* value -> mount (Unknown for unlisted values).
LampMount lampMountOf(std::string_view value);

struct FurnitureRecord {
  int64_t osm_id = 0;
  glm::dvec2 position{0};  // local metres
  FurnitureKind kind = FurnitureKind::Bench;
  // direction / traffic_signals:direction = forward|backward, relative to the node order of
  // the way nearest to it.
  NodeDirection direction = NodeDirection::Both;
  LampTags lamp;  // street lamps only
};

// Kind for one tag; `shelter` is the node's shelter=yes. Empty for tags that are no furniture.
std::optional<FurnitureKind> furnitureKindFor(std::string_view key, std::string_view value,
                                              bool shelter);

}  // namespace polis
