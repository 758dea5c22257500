#pragma once
// Street furniture mapped as OSM nodes (lamps, signals, benches, post boxes, phones, waste
// baskets, bollards, hydrants, bus stops) as records in the local frame. city/street_furniture
// places and orients them; the catalogue (city/furniture_catalogue.hpp) picks their models.
#include <array>
#include <cstddef>
#include <cstdint>
#include <glm/vec2.hpp>
#include <optional>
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

struct FurnitureRecord {
  int64_t osm_id = 0;
  glm::dvec2 position{0};  // local metres
  FurnitureKind kind = FurnitureKind::Bench;
  // direction / traffic_signals:direction = forward|backward, relative to the node order of
  // the way nearest to it.
  NodeDirection direction = NodeDirection::Both;
};

// Kind for one tag; `shelter` is the node's shelter=yes. Empty for tags that are no furniture.
std::optional<FurnitureKind> furnitureKindFor(std::string_view key, std::string_view value,
                                              bool shelter);

}  // namespace polis
