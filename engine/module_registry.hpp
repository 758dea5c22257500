#pragma once
// How render modules take their place in a frame without the frame pipeline knowing them:
// each registers a name and a draw order (one line: the table in module_registry.cpp for the
// engine's own, a `static constexpr ModuleRegistration kRegistration` in any other module
// type, which Renderer::module<T>() reads). The frame pipeline keeps its modules sorted by draw
// order, so what draws first never depends on the order the scene set things.
#include <cstdint>
#include <string_view>

namespace polis {

// Draw order within every pass, lowest first. Opaque modules nearer the camera on average come
// first: without a prepass they occlude the ground. The atmosphere comes before everything
// (the sky shades only what nothing covers; rain blends before the lamps' glow).
namespace draw_order {
inline constexpr int kSky = 100;
inline constexpr int kPrecipitation = 110;
inline constexpr int kLampGlow = 120;
inline constexpr int kBuildings = 200;
inline constexpr int kFacades = 210;
inline constexpr int kFlatGround = 300;
inline constexpr int kTerrain = 310;
inline constexpr int kGroundLayers = 320;
inline constexpr int kInstances = 400;
inline constexpr int kVehicles = 410;
inline constexpr int kOverlays = 900;  // debug and annotation layers over the city
}  // namespace draw_order

struct ModuleRegistration {
  std::string_view name;  // RenderModule::name(); one module of a name per frame pipeline
  int draw_order = draw_order::kOverlays;
};

// The registration of one of the engine's own modules by name; draw_order::kOverlays for a
// name the table does not know.
ModuleRegistration engineModule(std::string_view name);

}  // namespace polis
