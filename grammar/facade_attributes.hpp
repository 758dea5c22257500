#pragma once
// What a facade grammar may ask about the wall it lays out. Filled by city/ for each
// FacadeFrame, read by the CPU reference evaluator and mirrored field by field in the
// generated GLSL's FacadeQuery (grammar/glsl_codegen). No Vulkan, no OSM parsing here.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "grammar/wall_attribute_table.hpp"

namespace polis::grammar {

// Building classes a grammar can be chosen for (`grammar X for residential, ...`) and test in
// conditions (`class == retail`). city/ maps OSM building=*, shop=* and amenity=* onto them.
enum class BuildingClass : uint32_t {
  Residential,  // house, apartments, terrace, detached, residential, yes in residential areas
  Commercial,   // commercial, mixed use with shops above the ground floor
  Retail,       // retail, supermarket, kiosk, or any building with shop=*
  Office,       // office, government, bank
  Industrial,   // industrial, warehouse, factory, manufacture
  Garage,       // garage, garages, carport, parking
  Shed,         // shed, hut, barn, farm_auxiliary, greenhouse
  Church,       // church, cathedral, chapel, mosque, synagogue, temple
  Public,       // school, university, hospital, civic, public, train_station, hotel
  Other,        // anything else (building=yes with no better hint)
};
inline constexpr uint32_t kBuildingClassCount = 10;

std::string_view buildingClassName(BuildingClass c);
std::optional<BuildingClass> buildingClassFromName(std::string_view name);

// building:material=* as the facade sees it; Unknown lets the grammar's own material stand.
enum class WallMaterial : uint32_t { Unknown, Plaster, Brick, Stone, Concrete, Glass, Wood, Metal };
inline constexpr uint32_t kWallMaterialCount = 8;

std::string_view wallMaterialName(WallMaterial m);
// OSM building:material values (plaster, brick, stone, sandstone, concrete, glass, wood,
// timber_framing, metal, steel, ...); Unknown for anything else.
WallMaterial wallMaterialFromOsm(std::string_view value);

inline constexpr uint32_t kMaxEntrancesPerFacade = 4;

// Names of values for grammar conditions (the table's value-of-name column).
std::optional<uint32_t> buildingClassValue(std::string_view name);
std::optional<uint32_t> shopKindValue(std::string_view name);
std::optional<uint32_t> wallMaterialValue(std::string_view name);

#define POLIS_WALL_ATTRIBUTE_MEMBER(E, member, type, init, ...) type member = init;

struct FacadeAttributes {
  float width_m = 0;   // along the wall
  float height_m = 0;  // wall base to eaves
  float levels = 1;    // storeys on this wall, >= 1 (fractional values are allowed)
  uint32_t seed = 0;   // stable per building (from the OSM type and id)
  // The table's attributes (wall_attribute_table.hpp): building_class, shop_kind (0: no shop;
  // else an id from grammar/shop_kinds.hpp), material, ...
  POLIS_WALL_ATTRIBUTES(POLIS_WALL_ATTRIBUTE_MEMBER)
  uint32_t entrance_count = 0;  // <= kMaxEntrancesPerFacade, sorted by u
  std::array<float, kMaxEntrancesPerFacade> entrance_u{};  // metres along the wall, door centres
  uint32_t entrance_main_mask = 0;  // bit i: entrance i is entrance=main
};

// The table's attributes by index, in table order.
#define POLIS_WALL_ATTRIBUTE_ONE(...) +1
inline constexpr uint32_t kWallAttributeCount = 0 POLIS_WALL_ATTRIBUTES(POLIS_WALL_ATTRIBUTE_ONE);

struct WallAttributeInfo {
  std::string_view name;    // in grammars
  std::string_view member;  // FacadeAttributes and the shaders' FacadeQuery field
  uint32_t component;       // of FacadeInstance::ids
  uint32_t shift, bits;
  uint32_t values;          // valid values are 0 .. values - 1
  // The field's bits, below the shift.
  constexpr uint32_t mask() const { return bits >= 32 ? 0xFFFFFFFFu : (1u << bits) - 1u; }
  std::optional<uint32_t> (*value_of_name)(std::string_view);  // nullptr: numbers only
  std::string_view what;    // "building class": what an unknown value name is not
};
extern const std::array<WallAttributeInfo, kWallAttributeCount> kWallAttributes;

uint32_t wallAttributeValue(const FacadeAttributes& attributes, uint32_t index);
void setWallAttributeValue(FacadeAttributes& attributes, uint32_t index, uint32_t value);
// Whether `value` is one the attribute can hold.
bool wallAttributeValueValid(uint32_t index, uint32_t value);

}  // namespace polis::grammar
