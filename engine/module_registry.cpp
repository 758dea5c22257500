#include "engine/module_registry.hpp"

#include <array>

namespace polis {
namespace {

// The engine's modules, one line each.
constexpr std::array kEngineModules{
    ModuleRegistration{"sky", draw_order::kSky},
    ModuleRegistration{"precipitation", draw_order::kPrecipitation},
    ModuleRegistration{"lamp_glow", draw_order::kLampGlow},
    ModuleRegistration{"buildings", draw_order::kBuildings},
    ModuleRegistration{"facades", draw_order::kFacades},
    ModuleRegistration{"ground", draw_order::kFlatGround},
    ModuleRegistration{"terrain", draw_order::kTerrain},
    ModuleRegistration{"ground layers", draw_order::kGroundLayers},
    ModuleRegistration{"trees", draw_order::kInstances},
};

}  // namespace

ModuleRegistration engineModule(std::string_view name) {
  for (const ModuleRegistration& r : kEngineModules)
    if (r.name == name) return r;
  return {name, draw_order::kOverlays};
}

}  // namespace polis
