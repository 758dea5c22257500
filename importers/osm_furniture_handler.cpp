#include "importers/osm_furniture_handler.hpp"

#include "importers/tag_values.hpp"

#include <algorithm>
#include <cstring>
#include <utility>

namespace polis {
namespace {

struct TagRule {
  std::string_view key, value;
  FurnitureKind kind;
};

constexpr std::array<TagRule, 9> kRules{{
    {"highway", "street_lamp", FurnitureKind::StreetLamp},
    {"highway", "traffic_signals", FurnitureKind::TrafficSignals},
    {"highway", "bus_stop", FurnitureKind::BusStop},
    {"amenity", "bench", FurnitureKind::Bench},
    {"amenity", "post_box", FurnitureKind::PostBox},
    {"amenity", "telephone", FurnitureKind::Telephone},
    {"amenity", "waste_basket", FurnitureKind::WasteBasket},
    {"barrier", "bollard", FurnitureKind::Bollard},
    {"emergency", "fire_hydrant", FurnitureKind::FireHydrant},
}};

// The keys the rules read, each once: a node is looked at for every key, not every rule.
constexpr std::array<const char*, 4> kKeys{"highway", "amenity", "barrier", "emergency"};

LampTags lampTagsOf(const osmium::TagList& tags) {
  LampTags lamp;
  if (const char* mount = tags.get_value_by_key("lamp_mount")) lamp.mount = lampMountOf(mount);
  if (const char* count = tags.get_value_by_key("light:count"))
    if (const auto n = parseNumber(count)) lamp.light_count = uint8_t(std::clamp(*n, 1.0, 8.0));
  if (const char* colour = tags.get_value_by_key("light:colour")) lamp.colour = parseColour(colour);
  if (const char* direction = tags.get_value_by_key("light:direction"))
    if (const auto d = parseDirection(direction)) lamp.direction_deg = float(*d);
  if (const char* height = tags.get_value_by_key("height"))
    if (const auto h = parseLength(height); h && *h > 0.3 && *h < 40) lamp.height_m = float(*h);
  if (const char* lit = tags.get_value_by_key("light:lit")) lamp.lit = lit;
  return lamp;
}

}  // namespace

LampMount lampMountOf(std::string_view value) {
  if (value == "straight_mast" || value == "cast_steel_mast" || value == "mast")
    return LampMount::StraightMast;
  if (value == "bent_mast") return LampMount::BentMast;
  if (value == "wall" || value == "wall_mounted") return LampMount::Wall;
  if (value == "suspension_wire" || value == "wire") return LampMount::SuspensionWire;
  if (value == "ground") return LampMount::Ground;
  if (value == "power_pole" || value == "pole") return LampMount::PowerPole;
  return LampMount::Unknown;
}

const std::array<std::string_view, kFurnitureKindCount> kFurnitureKindNames{
    "street_lamp", "traffic_signals", "bench",   "post_box", "telephone",
    "waste_basket", "bollard",        "fire_hydrant", "bus_stop", "bus_shelter"};

std::optional<FurnitureKind> furnitureKindFor(std::string_view key, std::string_view value,
                                              bool shelter) {
  for (const TagRule& rule : kRules) {
    if (rule.key != key || rule.value != value) continue;
    if (rule.kind == FurnitureKind::BusStop && shelter) return FurnitureKind::BusShelter;
    return rule.kind;
  }
  return std::nullopt;
}

void OsmFurnitureHandler::node(const osmium::Node& node) {
  const osmium::TagList& tags = node.tags();
  if (tags.empty() || !node.location().valid()) return;
  const char* shelter = tags.get_value_by_key("shelter");
  const bool has_shelter = shelter && std::strcmp(shelter, "yes") == 0;
  for (const char* key : kKeys) {
    const char* value = tags.get_value_by_key(key);
    if (!value) continue;
    const std::optional<FurnitureKind> kind = furnitureKindFor(key, value, has_shelter);
    if (!kind) continue;
    FurnitureRecord record;
    record.osm_id = node.id();
    record.position = {node.location().lat(), node.location().lon()};
    record.kind = *kind;
    const char* direction = tags.get_value_by_key("traffic_signals:direction");
    if (!direction) direction = tags.get_value_by_key("direction");
    if (direction && std::strcmp(direction, "forward") == 0)
      record.direction = NodeDirection::Forward;
    if (direction && std::strcmp(direction, "backward") == 0)
      record.direction = NodeDirection::Backward;
    if (record.kind == FurnitureKind::StreetLamp) record.lamp = lampTagsOf(tags);
    m_furniture.push_back(record);
    return;  // one object per node: a lamp tagged as a bollard too is still one lamp
  }
}

void OsmFurnitureHandler::finish(const LocalFrame& frame, std::vector<FurnitureRecord>& furniture) {
  for (FurnitureRecord& f : m_furniture) f.position = frame.toLocal2d(f.position.x, f.position.y);
  furniture = std::move(m_furniture);
}

}  // namespace polis
