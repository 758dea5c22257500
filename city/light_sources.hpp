#pragma once
// Night lights of the city as CPU records in the local frame: street lamps (mapped and
// generated along lit roads), shop fronts and shop signs. The engine (Renderer::setLights)
// switches them on per frame with lightIsOn() and feeds them to its clustered shading.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "city/opening_hours.hpp"

namespace polis {

enum class LightKind : uint8_t {
  MappedLamp,     // highway=street_lamp
  GeneratedLamp,  // placed along a lit road without mapped lamps
  ShopFront,      // warm light in front of a shop's ground floor
  Sign,           // the shop's sign above it
  Synthetic,      // added by benchmarks and tests
};
inline constexpr std::size_t kLightKindCount = 5;
extern const std::array<std::string_view, kLightKindCount> kLightKindNames;

// Radiometric convention: `intensity` is in the units of the daylight model's sun colour
// (engine/scene_look.hpp), so a surface facing a light at distance d receives
// colour * intensity / d^2 before the range window, as it receives the sun colour.
struct LightSource {
  glm::vec3 position{0};          // local metres
  glm::vec3 colour{1};            // linear RGB, brightest channel 1
  float intensity = 1;
  float range_m = 10;             // no light beyond; smooth falloff to 0 at the range
  glm::vec3 direction{0, 0, -1};  // spot axis (unit); ignored by point lights
  float spot_outer_deg = 180;     // half angle where a spot reaches 0; >= 90: point light
  float spot_inner_deg = 180;     // half angle of the full-intensity core
  LightKind kind = LightKind::Synthetic;
  // Index into LightSet::hours: on only while open; -1: on whenever it is dark.
  int32_t hours = -1;
  // On when FrameOptions::night reaches this (0 day .. 1 night).
  float min_night = 0.3f;
  // Radius of the glowing part seen from the street (a lamp's diffuser); 0: the light itself
  // is not seen (shop fronts light the pavement from the window, which the facade shows).
  float glow_radius_m = 0;
};

struct LightSet {
  std::vector<LightSource> lights;
  std::vector<OpeningHours> hours;  // schedules shared by lights
};

// Whether `light` shines at this darkness, local hour and weekday (0 Monday).
bool lightIsOn(const LightSet& set, const LightSource& light, float night, float local_hour,
               int weekday);

struct LightCounts {
  std::array<std::size_t, kLightKindCount> per_kind{};
  std::size_t total() const;
};
LightCounts countLights(const LightSet& set);

}  // namespace polis
