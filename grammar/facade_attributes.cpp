#include "grammar/facade_attributes.hpp"

#include <string>

namespace polis::grammar {
namespace {

constexpr std::string_view kClassNames[kBuildingClassCount] = {
    "residential", "commercial", "retail", "office", "industrial",
    "garage",      "shed",       "church", "public", "other"};

constexpr std::string_view kMaterialNames[kWallMaterialCount] = {
    "unknown", "plaster", "brick", "stone", "concrete", "glass", "wood", "metal"};

}  // namespace

std::string_view buildingClassName(BuildingClass c) {
  const auto i = static_cast<uint32_t>(c);
  return i < kBuildingClassCount ? kClassNames[i] : "other";
}

std::optional<BuildingClass> buildingClassFromName(std::string_view name) {
  for (uint32_t i = 0; i < kBuildingClassCount; ++i)
    if (kClassNames[i] == name) return static_cast<BuildingClass>(i);
  return std::nullopt;
}

std::string_view wallMaterialName(WallMaterial m) {
  const auto i = static_cast<uint32_t>(m);
  return i < kWallMaterialCount ? kMaterialNames[i] : "unknown";
}

WallMaterial wallMaterialFromOsm(std::string_view value) {
  struct Entry {
    std::string_view osm;
    WallMaterial material;
  };
  // Values seen on building:material in Aachen and Monaco, plus the wiki's documented ones.
  static constexpr Entry kTable[] = {
      {"plaster", WallMaterial::Plaster},  {"render", WallMaterial::Plaster},
      {"stucco", WallMaterial::Plaster},   {"brick", WallMaterial::Brick},
      {"bricks", WallMaterial::Brick},     {"clinker", WallMaterial::Brick},
      {"stone", WallMaterial::Stone},      {"sandstone", WallMaterial::Stone},
      {"limestone", WallMaterial::Stone},  {"granite", WallMaterial::Stone},
      {"marble", WallMaterial::Stone},     {"concrete", WallMaterial::Concrete},
      {"cement_block", WallMaterial::Concrete}, {"reinforced_concrete", WallMaterial::Concrete},
      {"glass", WallMaterial::Glass},      {"mirror", WallMaterial::Glass},
      {"wood", WallMaterial::Wood},        {"timber_framing", WallMaterial::Wood},
      {"timber", WallMaterial::Wood},      {"metal", WallMaterial::Metal},
      {"steel", WallMaterial::Metal},      {"metal_plates", WallMaterial::Metal},
      {"aluminium", WallMaterial::Metal},
  };
  for (const auto& e : kTable)
    if (e.osm == value) return e.material;
  return WallMaterial::Unknown;
}

}  // namespace polis::grammar
