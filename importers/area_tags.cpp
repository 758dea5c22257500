#include "importers/area_tags.hpp"

#include <cstring>

#include "importers/street_tags.hpp"
#include "importers/tag_reading.hpp"
#include "importers/tag_values.hpp"

namespace polis {

std::optional<AreaKind> areaKindOf(const osmium::TagList& tags, bool multipolygon) {
  const char* building = tags.get_value_by_key("building");
  if (building && !is(building, "no")) return std::nullopt;
  if (const char* layer = tags.get_value_by_key("layer"); layer && layer[0] == '-') {
    return std::nullopt;  // underground
  }
  const std::string highway = tags.get_value_by_key("highway", "");
  if (!highway.empty() && (multipolygon || is(tags.get_value_by_key("area"), "yes"))) {
    if (oneOf(highway, {"pedestrian", "footway", "path", "cycleway", "steps"})) {
      return AreaKind::Pedestrian;
    }
    bool link = false;
    const auto road_class = roadClassOf(highway, link);
    if (road_class && isVehicleRoad(*road_class)) return AreaKind::RoadArea;
    if (highway == "platform") return AreaKind::Pedestrian;
  }
  if (const char* area_highway = tags.get_value_by_key("area:highway")) {
    if (oneOf(area_highway, {"pedestrian", "footway", "path", "cycleway", "steps", "platform"})) {
      return AreaKind::Pedestrian;
    }
    bool link = false;
    const auto road_class = roadClassOf(area_highway, link);
    if (road_class && isVehicleRoad(*road_class)) return AreaKind::RoadArea;
  }
  if (is(tags.get_value_by_key("amenity"), "parking")) {
    const std::string parking = tags.get_value_by_key("parking", "surface");
    if (oneOf(parking, {"underground", "multi-storey", "rooftop"})) return std::nullopt;
    return AreaKind::Parking;
  }
  const std::string natural = tags.get_value_by_key("natural", "");
  const std::string waterway = tags.get_value_by_key("waterway", "");
  const std::string landuse = tags.get_value_by_key("landuse", "");
  if (natural == "water" || oneOf(waterway, {"riverbank", "dock"}) ||
      oneOf(landuse, {"basin", "reservoir"}) || tags.has_key("water")) {
    return AreaKind::Water;
  }
  const std::string leisure = tags.get_value_by_key("leisure", "");
  if (oneOf(leisure, {"park", "playground", "dog_park", "recreation_ground"})) {
    return AreaKind::Park;
  }
  if (oneOf(leisure, {"garden", "golf_course", "common"})) return AreaKind::Grass;
  if (oneOf(leisure, {"pitch", "track"})) return AreaKind::Pitch;
  if (natural == "wood") return AreaKind::Forest;
  if (oneOf(natural, {"grassland", "wetland"})) return AreaKind::Meadow;
  if (oneOf(natural, {"scrub", "heath"})) return AreaKind::Scrub;
  if (oneOf(natural, {"sand", "beach"})) return AreaKind::Sand;
  if (oneOf(natural, {"bare_rock", "scree", "shingle"})) return AreaKind::Bare;
  static constexpr std::pair<std::string_view, AreaKind> kLanduse[] = {
      {"residential", AreaKind::Residential},
      {"commercial", AreaKind::Commercial},
      {"retail", AreaKind::Commercial},
      {"industrial", AreaKind::Industrial},
      {"railway", AreaKind::Railway},
      {"farmland", AreaKind::Farmland},
      {"farmyard", AreaKind::Farmland},
      {"orchard", AreaKind::Farmland},
      {"vineyard", AreaKind::Farmland},
      {"plant_nursery", AreaKind::Farmland},
      {"meadow", AreaKind::Meadow},
      {"grass", AreaKind::Grass},
      {"village_green", AreaKind::Grass},
      {"flowerbed", AreaKind::Grass},
      {"recreation_ground", AreaKind::Park},
      {"cemetery", AreaKind::Cemetery},
      {"allotments", AreaKind::Allotments},
      {"forest", AreaKind::Forest},
      {"construction", AreaKind::Bare},
      {"brownfield", AreaKind::Bare},
      {"greenfield", AreaKind::Meadow},
      {"landfill", AreaKind::Bare},
      {"quarry", AreaKind::Bare},
  };
  for (const auto& [value, kind] : kLanduse) {
    if (value == landuse) return kind;
  }
  if (is(tags.get_value_by_key("amenity"), "grave_yard")) return AreaKind::Cemetery;
  return std::nullopt;
}

std::optional<WaterwayKind> waterwayKindOf(std::string_view waterway) {
  if (waterway == "river") return WaterwayKind::River;
  if (waterway == "stream" || waterway == "brook") return WaterwayKind::Stream;
  if (waterway == "canal") return WaterwayKind::Canal;
  if (waterway == "ditch") return WaterwayKind::Ditch;
  if (waterway == "drain") return WaterwayKind::Drain;
  return std::nullopt;
}

double defaultWaterwayWidthM(WaterwayKind kind) {
  switch (kind) {
    case WaterwayKind::River:
      return 12.0;
    case WaterwayKind::Canal:
      return 10.0;
    case WaterwayKind::Stream:
      return 2.5;
    default:
      return 1.5;
  }
}

void applyWaterwayTags(const osmium::TagList& tags, WaterwayRecord& waterway,
                       const std::string& where, Diagnostics& diagnostics) {
  waterway.kind =
      waterwayKindOf(tags.get_value_by_key("waterway", "")).value_or(WaterwayKind::Stream);
  waterway.width_m =
      readWidth(tags, "width", where, diagnostics).value_or(defaultWaterwayWidthM(waterway.kind));
  const char* tunnel = tags.get_value_by_key("tunnel");
  waterway.tunnel = tunnel && !is(tunnel, "no");
}

}  // namespace polis
