#include "grammar/terminal_info.hpp"

namespace polis::grammar {
namespace {
constexpr std::string_view kNames[kMaterialCount] = {
    "wall", "plaster", "brick", "stone", "concrete", "glass", "frame",
    "wood", "metal", "door", "sign", "awning", "roof"};
}

std::string_view materialName(Material m) {
  const auto i = static_cast<uint32_t>(m);
  return i < kMaterialCount ? kNames[i] : "wall";
}

bool materialFromName(std::string_view name, Material& out) {
  for (uint32_t i = 0; i < kMaterialCount; ++i)
    if (kNames[i] == name) {
      out = static_cast<Material>(i);
      return true;
    }
  return false;
}

}  // namespace polis::grammar
