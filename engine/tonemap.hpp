#pragma once
// The display mapping of shaders/shared/tonemap.glsl on the CPU (the clear colour, tests):
// Khronos PBR Neutral's highlight compression without its black offset.
#include <algorithm>
#include <glm/common.hpp>
#include <glm/vec3.hpp>

namespace polis {

inline constexpr float kTonemapStart = 0.76f;
inline constexpr float kTonemapDesaturation = 0.15f;

// Linear in, linear out: identity while every channel is below kTonemapStart, then a smooth
// roll-off of the peak towards 1 (never reaching it), desaturating towards white.
inline glm::vec3 tonemap(glm::vec3 colour) {
  colour = glm::max(colour, glm::vec3(0.0f));
  const float peak = std::max(colour.r, std::max(colour.g, colour.b));
  if (peak < kTonemapStart) return colour;
  const float d = 1.0f - kTonemapStart;
  const float new_peak = 1.0f - d * d / (peak + d - kTonemapStart);
  colour *= new_peak / peak;
  const float g = 1.0f - 1.0f / (kTonemapDesaturation * (peak - new_peak) + 1.0f);
  return glm::mix(colour, glm::vec3(new_peak), g);
}

}  // namespace polis
