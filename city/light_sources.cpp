#include "city/light_sources.hpp"

#include <numeric>

namespace polis {

const std::array<std::string_view, kLightKindCount> kLightKindNames{
    "mapped lamps", "generated lamps", "shop fronts", "signs", "synthetic"};

bool lightIsOn(const LightSet& set, const LightSource& light, float night, float local_hour,
               int weekday) {
  if (night < light.min_night) return false;
  if (light.hours < 0) return true;
  if (static_cast<std::size_t>(light.hours) >= set.hours.size()) return true;
  return set.hours[static_cast<std::size_t>(light.hours)].isOpen(weekday, local_hour);
}

std::size_t LightCounts::total() const {
  return std::accumulate(per_kind.begin(), per_kind.end(), std::size_t{0});
}

LightCounts countLights(const LightSet& set) {
  LightCounts counts;
  for (const LightSource& light : set.lights) ++counts.per_kind[static_cast<std::size_t>(light.kind)];
  return counts;
}

}  // namespace polis
