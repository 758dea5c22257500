#pragma once
// The terminal table shared by the grammar compiler and the engine's facade module. The
// generated GLSL carries the same table (kTerminalMaterial, kTerminalColour, kTerminalDepth,
// kTerminalAsset, kTerminalFlags) indexed by the same terminal id, so C++ and shaders agree.
#include <cstdint>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

namespace polis::grammar {

// Surface a terminal is made of; the engine picks BRDF parameters and procedural detail by it.
// Values are written into kTerminalMaterial as uint, so the order is part of the GPU contract.
enum class Material : uint32_t {
  Wall,      // the building's own wall: building:colour and building:material decide
  Plaster,
  Brick,
  Stone,
  Concrete,
  Glass,
  Frame,     // window and door frames, mullions
  Wood,
  Metal,
  Door,
  Sign,      // shop sign band; the engine draws the shop icon on it when flagged
  Awning,
  Roof,      // roof-coloured bands such as dormer cheeks or eaves boards
};
inline constexpr uint32_t kMaterialCount = 13;

std::string_view materialName(Material m);
// Name as written in `.fgr` files (`material glass;`) -> material; false when unknown.
bool materialFromName(std::string_view name, Material& out);

// Where a terminal's colour comes from. Constant uses colour_linear.
enum class ColourSource : uint32_t { Constant, Wall, Shop };

// Bits of kTerminalFlags / TerminalInfo::flags.
inline constexpr uint32_t kTerminalFlagLit = 1u;         // window that may be lit at night
inline constexpr uint32_t kTerminalFlagSign = 2u;        // shop sign: draw the shop's icon
inline constexpr uint32_t kTerminalFlagColourWall = 4u;  // colour from the building's wall
inline constexpr uint32_t kTerminalFlagColourShop = 8u;  // colour from the shop kind's sign

// Terminal id 0 is always "none": returned when a point cannot be resolved (step bound hit,
// unknown grammar). The engine draws it as plain wall.
inline constexpr uint32_t kTerminalNone = 0;

struct TerminalInfo {
  std::string name;       // as declared (`terminal Glass`); "none" for id 0
  uint32_t grammar = 0;   // id of the declaring grammar (0 for the none terminal)
  Material material = Material::Wall;
  glm::vec3 colour_linear{0.5f};  // linear RGB; meaningful when colour_source == Constant
  ColourSource colour_source = ColourSource::Wall;
  float depth_m = 0;      // > 0 recessed into the wall, < 0 protruding
  uint32_t asset = 0;     // 0 none, else 1 + index into Library::assets
  uint32_t flags = 0;     // kTerminalFlag* bits (colour-source bits included)
};

}  // namespace polis::grammar
