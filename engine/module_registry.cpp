#include "engine/module_registry.hpp"

#include <array>

namespace polis {
namespace {

// The modules the renderer creates itself, one line each; every other module type registers
// with its own kRegistration line.
constexpr std::array kEngineModules{
    ModuleRegistration{"sky", draw_order::kSky},
    ModuleRegistration{"precipitation", draw_order::kPrecipitation},
    ModuleRegistration{"lamp_glow", draw_order::kLampGlow},
};

}  // namespace

ModuleRegistration engineModule(std::string_view name) {
  for (const ModuleRegistration& r : kEngineModules)
    if (r.name == name) return r;
  return {name, draw_order::kOverlays};
}

}  // namespace polis
