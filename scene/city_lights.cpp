#include "scene/city_lights.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include <glm/common.hpp>

#include "scene/city_loader.hpp"

namespace polis {

void buildCityLights(LoadedCity& city, const std::string& file_label, Diagnostics& diagnostics) {
  const auto start = std::chrono::steady_clock::now();
  CityLightStats stats;
  LightSet set;
  const Terrain* terrain = city.terrain.get();
  GroundHeightFn ground_height;
  if (terrain && !terrain->isFlat())
    ground_height = [terrain](double x, double y) { return terrain->surfaceHeightAt(x, y); };
  const FurnitureStyle& lamp_style =
      city.furniture_styles[static_cast<std::size_t>(FurnitureKind::StreetLamp)];
  std::vector<std::size_t> head_records;
  set.lights = mappedLampLights(city.import.furniture, city.furniture, lamp_style, &stats.lamps,
                                &head_records);
  // Before the generated lamps: a mapped lamp tagged off still covers its street (it is there,
  // switched off), so the generator must not light that stretch either.
  std::vector<LightSource> mapped_positions = set.lights;
  applyLampSchedules(city.import.furniture, head_records, file_label, set, diagnostics,
                     &stats.schedules);
  std::vector<LightSource> generated = generateRoadLamps(
      city.import.streets, city.import.street_nodes, mapped_positions, ground_height, &stats.lamps);
  set.lights.insert(set.lights.end(), generated.begin(), generated.end());
  addShopLights(city.mesh, city.import.buildings, file_label, set, diagnostics, &stats.shops);
  stats.counts = countLights(set);
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  city.lights = std::move(set);
  city.light_stats = stats;
}

std::string lightSummary(const CityLightStats& stats) {
  std::string line = "lights: " + std::to_string(stats.counts.total()) + " (";
  for (std::size_t k = 0; k < kLightKindCount; ++k) {
    if (k == static_cast<std::size_t>(LightKind::Synthetic)) continue;
    line += (k ? ", " : "") + std::to_string(stats.counts.per_kind[k]) + " " +
            std::string(kLightKindNames[k]);
  }
  char tail[320];
  std::snprintf(tail, sizeof tail,
                "); %zu generated lamps dropped near mapped ones; mapped heads by light:lit: %zu "
                "on a timetable, %zu day and night, %zu switched off; %zu shops with "
                "opening_hours, %zu unreadable; in %.2f s\n",
                stats.lamps.suppressed, stats.schedules.scheduled, stats.schedules.always,
                stats.schedules.switched_off, stats.shops.with_hours, stats.shops.bad_hours,
                stats.seconds);
  return line + tail;
}

std::vector<LightSource> syntheticLights(std::size_t count, double centre_x, double centre_y,
                                         double ground_z, double radius_m, uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<LightSource> lights;
  lights.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    // Uniform over the disc: sqrt of a uniform radius share.
    const double r = radius_m * std::sqrt(unit(random));
    const double a = 6.283185307 * unit(random);
    LightSource light = streetLampHead(
        glm::vec3(float(centre_x + r * std::cos(a)), float(centre_y + r * std::sin(a)),
                  float(ground_z + 4.0 + 4.0 * unit(random))),
        glm::vec3(0, 0, -1), LightKind::Synthetic);
    // Half point lights, half spots, in a few colours, so both paths are exercised.
    if (i % 2 == 1) light.spot_outer_deg = light.spot_inner_deg = 180;
    const float hue = float(unit(random));
    light.colour = glm::mix(glm::vec3(1.0f, 0.8f, 0.58f), glm::vec3(0.75f, 0.85f, 1.0f), hue);
    light.range_m = float(15.0 + 15.0 * unit(random));
    lights.push_back(light);
  }
  return lights;
}

}  // namespace polis
