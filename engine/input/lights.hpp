#pragma once
// Local lights as the engine shades them (clustered Forward+), and the rule that switches them
// on per frame. What a light stands for (a street lamp, a shop front) and when it shines
// (opening hours, dusk) is the scene's business; the engine asks the switch whenever the
// darkness, hour or weekday of a frame changed.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <glm/vec3.hpp>

namespace polis {

// Radiometric convention: `intensity` is in the units of the daylight model's sun colour
// (engine/scene_look.hpp), so a surface facing a light at distance d receives
// colour * intensity / d^2 before the range window, as it receives the sun colour.
struct Light {
  glm::vec3 position{0};  // local metres
  glm::vec3 colour{1};    // linear RGB, brightest channel 1
  float intensity = 1;
  float range_m = 10;             // no light beyond; smooth falloff to 0 at the range
  glm::vec3 direction{0, 0, -1};  // spot axis (unit); ignored by point lights
  float spot_outer_deg = 180;     // half angle where a spot reaches 0; >= 90: point light
  float spot_inner_deg = 180;     // half angle of the full-intensity core
  // Radius of the glowing part seen from the street (a lamp's diffuser); 0: the light itself
  // is not seen, only what it lights.
  float glow_radius_m = 0;
};

// Whether light `index` (of the span given with it) shines at this darkness (0 day .. 1
// night), local hour and weekday (0 Monday). Must be deterministic.
using LightSwitch =
    std::function<bool(std::size_t index, float night, float local_hour, int weekday)>;

}  // namespace polis
