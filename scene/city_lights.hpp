#pragma once
// The city's night lights (city/light_sources.hpp) from its imported records: mapped and
// generated street lamps, shop fronts and signs. Built once the city is generated.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "city/lamp_schedule.hpp"
#include "city/light_sources.hpp"
#include "city/shop_lights.hpp"
#include "city/street_lamps.hpp"
#include "importers/diagnostics.hpp"

namespace polis {

struct LoadedCity;  // scene/city_loader.hpp

struct CityLightStats {
  LampScheduleStats schedules;  // light:lit of mapped lamps
  StreetLampStats lamps;
  ShopLightStats shops;
  LightCounts counts;
  double seconds = 0;
};

// Fills city.lights and city.light_stats; `file_label` names the OSM file in warnings.
void buildCityLights(LoadedCity& city, const std::string& file_label, Diagnostics& diagnostics);

// "lights: N (a mapped lamps, b generated lamps, ...) in S s", one line.
std::string lightSummary(const CityLightStats& stats);

// `count` always-on lights scattered around `centre` (local metres) within `radius_m`, at
// street-lamp heights over `ground_z`: benchmarks use them to reach a light count the city
// lacks. Deterministic for a seed.
std::vector<LightSource> syntheticLights(std::size_t count, double centre_x, double centre_y,
                                         double ground_z, double radius_m, uint32_t seed);

}  // namespace polis
