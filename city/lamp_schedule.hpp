#pragma once
// light:lit=* of mapped street lamps: when their heads shine. Dusk-to-dawn lamps (and untagged
// ones) shine whenever it is dark; 24/7 ones day and night; lamps tagged off never; a schedule
// in opening_hours syntax ("Mo-Su 17:00-01:00", many towns switch lamps off after midnight)
// while it is dark and within the schedule.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "city/light_sources.hpp"
#include "importers/diagnostics.hpp"
#include "importers/furniture_record.hpp"

namespace polis {

struct LampSchedule {
  enum class Mode : uint8_t { WhenDark, Always, Never, Hours } mode = Mode::WhenDark;
  OpeningHours hours;  // Mode::Hours
};

// The value's schedule, or nullopt (reason in `error`) when it is none of the known words and
// no readable opening_hours either.
std::optional<LampSchedule> parseLampLit(std::string_view value, std::string* error = nullptr);

struct LampScheduleStats {
  std::size_t scheduled = 0;   // heads on a timetable
  std::size_t always = 0;      // heads lit day and night
  std::size_t switched_off = 0;  // heads dropped: their lamp is tagged off
  std::size_t unreadable = 0;  // lamps whose value was not understood (lit when dark)
};

// Applies each mapped lamp's light:lit to its heads in `set.lights` (head_records[i]: the record
// of set.lights[i], as mappedLampLights gave them; lights beyond head_records are left alone).
// Heads of lamps tagged off are removed; timetables go to set.hours. An unreadable value warns
// "bad-light-lit" naming `file_label` and the node, once per lamp, and the lamp shines when dark.
void applyLampSchedules(const std::vector<FurnitureRecord>& records,
                        const std::vector<std::size_t>& head_records, const std::string& file_label,
                        LightSet& set, Diagnostics& diagnostics, LampScheduleStats* stats = nullptr);

}  // namespace polis
