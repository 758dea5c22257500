// Ground materials: colours, names, and the tag -> material rules.
#include <algorithm>
#include <cmath>
#include <string_view>

#include "city/ground_builder.hpp"

namespace polis {
namespace {

float linear(int srgb) {
  const float c = static_cast<float>(srgb) / 255.0f;
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

struct MaterialInfo {
  const char* name;
  int r, g, b;  // sRGB 0..255, picked to read well from above in daylight
};

// Indexed by GroundMaterial.
constexpr MaterialInfo kMaterials[kGroundMaterialCount] = {
    {"residential", 160, 158, 148},   {"commercial", 170, 160, 154},
    {"industrial", 160, 156, 164},    {"railway", 150, 142, 132},
    {"farmland", 204, 194, 134},      {"meadow", 152, 176, 98},
    {"cemetery", 140, 166, 122},      {"allotments", 166, 182, 122},
    {"park", 122, 166, 92},           {"forest", 62, 96, 52},
    {"scrub", 116, 136, 76},          {"grass", 116, 162, 82},
    {"sand", 222, 206, 162},          {"bare", 172, 162, 146},
    {"pitch", 96, 152, 96},           {"parking", 122, 122, 124},
    {"water", 62, 102, 142},          {"asphalt", 74, 74, 77},
    {"concrete", 162, 162, 156},      {"sett", 116, 106, 100},
    {"paving_stones", 152, 142, 132}, {"unpaved", 166, 146, 116},
    {"pedestrian", 178, 168, 152},    {"steps", 166, 160, 150},
    {"footway", 156, 151, 146},       {"cycleway", 162, 112, 102},
    {"path_unpaved", 176, 156, 122},  {"sidewalk", 172, 167, 162},
    {"marking_white", 236, 236, 230}, {"bridge_structure", 146, 143, 139},
};

bool oneOf(std::string_view value, std::initializer_list<std::string_view> options) {
  for (auto option : options) {
    if (value == option) return true;
  }
  return false;
}

bool unpaved(std::string_view surface) {
  return oneOf(surface,
               {"unpaved", "gravel", "fine_gravel", "compacted", "dirt", "ground", "earth", "grass",
                "mud", "sand", "pebblestone", "woodchips", "rock", "grass_paver"});
}

}  // namespace

glm::vec3 groundMaterialColour(GroundMaterial material) {
  const auto& m = kMaterials[static_cast<int>(material)];
  return {linear(m.r), linear(m.g), linear(m.b)};
}

const char* groundMaterialName(GroundMaterial material) {
  return kMaterials[static_cast<int>(material)].name;
}

const char* groundLayerName(GroundLayer layer) {
  constexpr const char* kNames[] = {"areas", "water", "roads", "paths", "markings", "structures"};
  return kNames[static_cast<int>(layer)];
}

double groundLayerZ(GroundLayer layer, GroundMaterial material) {
  switch (layer) {
    case GroundLayer::Areas:
      return kAreaLayerZ + areaPriority(material) * kAreaPriorityStepZ;
    case GroundLayer::Water:
      return kWaterLayerZ;
    case GroundLayer::Roads:
      return kRoadLayerZ;
    case GroundLayer::Paths:
      return kPathLayerZ;
    case GroundLayer::Markings:
      return kMarkingLayerZ;
    case GroundLayer::Structures:
      return 0.0;
  }
  return 0.0;
}

GroundMaterial roadMaterial(const StreetWay& way) {
  const std::string_view s = way.surface;
  if (s.empty())
    return way.road_class == RoadClass::Track ? GroundMaterial::Unpaved : GroundMaterial::Asphalt;
  if (oneOf(s, {"concrete", "concrete:plates", "concrete:lanes", "cement"})) {
    return GroundMaterial::Concrete;
  }
  if (oneOf(s, {"sett", "cobblestone", "unhewn_cobblestone", "cobblestone:flattened", "stone"})) {
    return GroundMaterial::Sett;
  }
  if (oneOf(s, {"paving_stones", "paving_stones:30", "bricks", "brick", "metal", "wood"})) {
    return GroundMaterial::PavingStones;
  }
  if (unpaved(s)) return GroundMaterial::Unpaved;
  return GroundMaterial::Asphalt;  // asphalt, paved, chipseal and anything unknown
}

GroundMaterial pathMaterial(const StreetWay& way) {
  switch (way.road_class) {
    case RoadClass::Pedestrian:
      return GroundMaterial::Pedestrian;
    case RoadClass::Steps:
      return GroundMaterial::Steps;
    case RoadClass::Cycleway:
      return GroundMaterial::Cycleway;
    case RoadClass::Path:
    case RoadClass::Bridleway:
      return way.surface.empty() || unpaved(way.surface) ? GroundMaterial::PathUnpaved
                                                         : GroundMaterial::Footway;
    default:
      return unpaved(way.surface) ? GroundMaterial::PathUnpaved : GroundMaterial::Footway;
  }
}

GroundMaterial areaMaterial(AreaKind kind) {
  switch (kind) {
    case AreaKind::Residential:
      return GroundMaterial::Residential;
    case AreaKind::Commercial:
      return GroundMaterial::Commercial;
    case AreaKind::Industrial:
      return GroundMaterial::Industrial;
    case AreaKind::Railway:
      return GroundMaterial::Railway;
    case AreaKind::Farmland:
      return GroundMaterial::Farmland;
    case AreaKind::Meadow:
      return GroundMaterial::Meadow;
    case AreaKind::Grass:
      return GroundMaterial::Grass;
    case AreaKind::Park:
      return GroundMaterial::Park;
    case AreaKind::Cemetery:
      return GroundMaterial::Cemetery;
    case AreaKind::Allotments:
      return GroundMaterial::Allotments;
    case AreaKind::Forest:
      return GroundMaterial::Forest;
    case AreaKind::Scrub:
      return GroundMaterial::Scrub;
    case AreaKind::Sand:
      return GroundMaterial::Sand;
    case AreaKind::Bare:
      return GroundMaterial::Bare;
    case AreaKind::Pitch:
      return GroundMaterial::Pitch;
    case AreaKind::Parking:
      return GroundMaterial::Parking;
    case AreaKind::Pedestrian:
      return GroundMaterial::Pedestrian;
    case AreaKind::RoadArea:
      return GroundMaterial::Asphalt;
    case AreaKind::Water:
      return GroundMaterial::Water;
  }
  return GroundMaterial::Grass;
}

GroundLayer areaLayer(AreaKind kind) {
  switch (kind) {
    case AreaKind::Water:
      return GroundLayer::Water;
    case AreaKind::RoadArea:
      return GroundLayer::Roads;
    case AreaKind::Pedestrian:
      return GroundLayer::Paths;
    default:
      return GroundLayer::Areas;
  }
}

}  // namespace polis
