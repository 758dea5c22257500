#include "city/lamp_schedule.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <map>

namespace polis {
namespace {

std::string lowered(std::string_view text) {
  std::string s(text);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  const auto first = s.find_first_not_of(" \t");
  const auto last = s.find_last_not_of(" \t");
  return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
}

}  // namespace

std::optional<LampSchedule> parseLampLit(std::string_view value, std::string* error) {
  const std::string v = lowered(value);
  // Lamps switched by daylight, or by someone passing by at night: both are lit when dark.
  static constexpr std::array<std::string_view, 9> kWhenDark{
      "", "yes", "dusk-dawn", "sunset-sunrise", "dusk-dawn;yes", "automatic", "demand", "motion",
      "interval"};
  static constexpr std::array<std::string_view, 4> kAlways{"24/7", "permanent", "always", "24h"};
  static constexpr std::array<std::string_view, 5> kNever{"no", "off", "disused", "none", "broken"};
  auto in = [&](const auto& words) { return std::find(words.begin(), words.end(), v) != words.end(); };
  LampSchedule schedule;
  if (in(kWhenDark)) return schedule;
  if (in(kAlways)) {
    schedule.mode = LampSchedule::Mode::Always;
    return schedule;
  }
  if (in(kNever)) {
    schedule.mode = LampSchedule::Mode::Never;
    return schedule;
  }
  std::string reason;
  if (const auto hours = parseOpeningHours(value, &reason)) {
    schedule.mode = LampSchedule::Mode::Hours;
    schedule.hours = *hours;
    return schedule;
  }
  if (error) *error = reason;
  return std::nullopt;
}

void applyLampSchedules(const std::vector<FurnitureRecord>& records,
                        const std::vector<std::size_t>& head_records, const std::string& file_label,
                        LightSet& set, Diagnostics& diagnostics, LampScheduleStats* stats) {
  LampScheduleStats counts;
  std::map<std::string, int32_t> timetables;  // one set.hours entry per distinct value
  std::map<std::size_t, std::optional<LampSchedule>> per_record;
  std::vector<LightSource> kept;
  kept.reserve(set.lights.size());
  for (std::size_t i = 0; i < set.lights.size(); ++i) {
    LightSource light = set.lights[i];
    if (i >= head_records.size() || head_records[i] >= records.size()) {
      kept.push_back(light);
      continue;
    }
    const FurnitureRecord& record = records[head_records[i]];
    auto [it, first_head] = per_record.try_emplace(head_records[i]);
    if (first_head) {
      std::string error;
      it->second = parseLampLit(record.lamp.lit, &error);
      if (!it->second) {
        ++counts.unreadable;
        diagnostics.warn("bad-light-lit", file_label + " node " + std::to_string(record.osm_id),
                         "light:lit=\"" + record.lamp.lit + "\" not understood (" + error +
                             "); lit when dark");
      }
    }
    const LampSchedule schedule = it->second.value_or(LampSchedule{});
    switch (schedule.mode) {
      case LampSchedule::Mode::WhenDark: break;
      case LampSchedule::Mode::Never: ++counts.switched_off; continue;
      case LampSchedule::Mode::Always:
        light.min_night = 0;
        ++counts.always;
        break;
      case LampSchedule::Mode::Hours: {
        auto [t, added] = timetables.try_emplace(lowered(record.lamp.lit), int32_t(set.hours.size()));
        if (added) set.hours.push_back(schedule.hours);
        light.hours = t->second;
        ++counts.scheduled;
        break;
      }
    }
    kept.push_back(light);
  }
  set.lights = std::move(kept);
  if (stats) *stats = counts;
}

}  // namespace polis
