#pragma once
// Lit windows at night as light candidates: the CPU twin of the facade shader's choice
// (shaders/shared/window_light.glsl, runtime/facade_materials.glsl cellLight), so a lighting
// pass or an export sees exactly the windows the image shows lit.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "city/city_mesh.hpp"
#include "grammar/library.hpp"

namespace polis {

// Light codes, as the shader's: 0 dark, 1 warm home light, 2 cool office light, 3 shop front.
enum class WindowLight : uint32_t { Dark = 0, Home = 1, Office = 2, Shop = 3 };

// Share of windows lit at a local hour: rising through the evening, thinning after midnight.
float windowOccupancy(float hour);
// `random` in [0, 1) per window; night 0 day .. 1 night.
WindowLight windowLightFor(float random, bool shop_front, float night, float hour);

struct WindowLightCandidate {
  glm::vec3 position{0};  // centre of the window's cell on the wall plane, local metres
  glm::vec3 normal{0};    // out of the wall
  glm::vec2 size_m{0};    // cell width and height
  WindowLight light = WindowLight::Dark;
  uint32_t facade = 0;    // index into the frames given
};

// Every lit window cell of `frames` at (night, hour). Cells are found by evaluating each wall's
// grammar on a grid of `sample_m` (cells narrower than that may be missed).
std::vector<WindowLightCandidate> litWindows(const grammar::Library& library,
                                             std::span<const FacadeFrame> frames, float night,
                                             float hour, float sample_m = 0.3f);

}  // namespace polis
