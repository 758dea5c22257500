#include "city/window_lights.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <unordered_set>

#include "grammar/evaluator.hpp"
#include "grammar/terminal_info.hpp"

namespace polis {
namespace {

float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3 - 2 * t);
}

float fract(float x) { return x - std::floor(x); }

// The shader's per-cell random number: the same integer hash of cell, building seed and wall.
float cellRandom(uint32_t cell_key, uint32_t seed, float start_x) {
  uint32_t h = cell_key * 2654435761u ^ seed * 2246822519u ^ std::bit_cast<uint32_t>(start_x);
  h = (h ^ (h >> 15)) * 2246822519u;
  h ^= h >> 13;
  return float(h & 0xFFFFFFu) / 16777216.0f;
}

}  // namespace

float windowOccupancy(float hour) {
  if (hour < 6.0f) return 0.45f + (0.06f - 0.45f) * smoothstep(0.0f, 4.0f, hour);
  if (hour < 16.0f) return 0.1f;
  return 0.1f + (0.7f - 0.1f) * smoothstep(16.0f, 21.5f, hour);
}

WindowLight windowLightFor(float random, bool shop_front, float night, float hour) {
  if (night <= 0) return WindowLight::Dark;
  if (shop_front) return hour >= 15 && hour < 22 && night > 0.3f ? WindowLight::Shop : WindowLight::Dark;
  if (random >= windowOccupancy(hour) * night) return WindowLight::Dark;
  return fract(random * 7.31f) < 0.2f ? WindowLight::Office : WindowLight::Home;
}

std::vector<WindowLightCandidate> litWindows(const grammar::Library& library,
                                             std::span<const FacadeFrame> frames, float night,
                                             float hour, float sample_m) {
  std::vector<WindowLightCandidate> out;
  if (night <= 0 || sample_m <= 0) return out;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const FacadeFrame& frame = frames[f];
    const grammar::FacadeAttributes& a = frame.attributes;
    const uint32_t g = frame.grammar ? frame.grammar - 1 : library.grammarForClass(a.building_class);
    // The shader evaluates with the float size it is given; so does this.
    const float width = float(frame.width_m), height = float(frame.height_m);
    std::unordered_set<uint32_t> seen;
    for (float v = sample_m * 0.5f; v < height; v += sample_m)
      for (float u = sample_m * 0.5f; u < width; u += sample_m) {
        const grammar::EvalResult e = grammar::evaluate(library, g, a, u, v);
        if (e.terminal >= library.terminals.size() || !seen.insert(e.cell_key).second) continue;
        const grammar::TerminalInfo& t = library.terminals[e.terminal];
        if (t.material != grammar::Material::Glass) continue;
        const bool lit_flag = (t.flags & grammar::kTerminalFlagLit) != 0;
        const bool shop_front = a.shop_kind != 0 && !lit_flag;
        if (!lit_flag && !shop_front) continue;
        const WindowLight light =
            windowLightFor(cellRandom(e.cell_key, a.seed, frame.start_base.x), shop_front, night, hour);
        if (light == WindowLight::Dark) continue;
        const glm::vec2 centre = e.cell_min + e.cell_size * 0.5f;
        const glm::vec3 along(float(frame.direction.x), float(frame.direction.y), 0.0f);
        out.push_back({frame.start_base + along * centre.x + glm::vec3(0, 0, centre.y),
                       frame.normal, e.cell_size, light, uint32_t(f)});
      }
  }
  return out;
}

}  // namespace polis
