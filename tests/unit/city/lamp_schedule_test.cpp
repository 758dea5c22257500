// light:lit of mapped street lamps: dusk-to-dawn, day and night, switched off, timetables in
// opening_hours syntax, and unreadable values warned about by node while the lamp still shines.
#include "city/lamp_schedule.hpp"

#include <gtest/gtest.h>

namespace polis {
namespace {

TEST(LampSchedule, KnownWordsAndTimetables) {
  for (const char* dark : {"", "dusk-dawn", "Sunset-Sunrise", "yes", "motion"}) {
    const auto s = parseLampLit(dark);
    ASSERT_TRUE(s) << dark;
    EXPECT_EQ(s->mode, LampSchedule::Mode::WhenDark) << dark;
  }
  EXPECT_EQ(parseLampLit("24/7")->mode, LampSchedule::Mode::Always);
  EXPECT_EQ(parseLampLit(" no ")->mode, LampSchedule::Mode::Never);
  EXPECT_EQ(parseLampLit("off")->mode, LampSchedule::Mode::Never);
  const auto timetable = parseLampLit("Mo-Su 17:00-01:00");
  ASSERT_TRUE(timetable);
  EXPECT_EQ(timetable->mode, LampSchedule::Mode::Hours);
  EXPECT_TRUE(timetable->hours.isOpen(0, 23.5));
  EXPECT_TRUE(timetable->hours.isOpen(1, 0.5));  // Monday's span runs past midnight
  EXPECT_FALSE(timetable->hours.isOpen(1, 3.0));
  std::string error;
  EXPECT_FALSE(parseLampLit("when the mayor says so", &error));
  EXPECT_FALSE(error.empty());
}

TEST(LampSchedule, AppliedToEachLampsHeads) {
  std::vector<FurnitureRecord> records(4);
  const char* values[] = {"dusk-dawn", "no", "Mo-Su 17:00-01:00", "on full moons"};
  for (int i = 0; i < 4; ++i) {
    records[i].osm_id = 100 + i;
    records[i].kind = FurnitureKind::StreetLamp;
    records[i].lamp.lit = values[i];
  }
  records.push_back(records[0]);
  records.back().osm_id = 200;
  records.back().lamp.lit = "24/7";
  LightSet set;
  std::vector<std::size_t> heads;
  for (std::size_t r = 0; r < records.size(); ++r)
    for (int h = 0; h < 2; ++h) {  // two heads a lamp
      LightSource light;
      light.kind = LightKind::MappedLamp;
      light.position = {float(r), float(h), 5};
      set.lights.push_back(light);
      heads.push_back(r);
    }
  set.lights.push_back(LightSource{});  // not a mapped lamp: left alone
  Diagnostics diagnostics;
  LampScheduleStats stats;
  applyLampSchedules(records, heads, "city.osm", set, diagnostics, &stats);
  EXPECT_EQ(stats.switched_off, 2u);
  EXPECT_EQ(stats.scheduled, 2u);
  EXPECT_EQ(stats.always, 2u);
  EXPECT_EQ(stats.unreadable, 1u);
  ASSERT_EQ(set.lights.size(), 9u);
  ASSERT_EQ(diagnostics.count("bad-light-lit"), 1u);
  EXPECT_EQ(diagnostics.all()[0].where, "city.osm node 103");

  auto on = [&](std::size_t i, float night, float hour) {
    return lightIsOn(set, set.lights[i], night, hour, 2);
  };
  // Heads 0-1 dusk-dawn, 2-3 the timetable, 4-5 unreadable (dusk-dawn), 6-7 day and night.
  EXPECT_TRUE(on(0, 1, 3) && on(1, 1, 3));
  EXPECT_FALSE(on(0, 0, 12));
  EXPECT_TRUE(on(2, 1, 22));
  EXPECT_FALSE(on(2, 1, 3));  // switched off after 01:00
  EXPECT_TRUE(on(4, 1, 3));
  EXPECT_TRUE(on(6, 0, 12));
  EXPECT_EQ(set.lights[2].position.x, 2.0f);  // the switched-off lamp's heads are gone
}

}  // namespace
}  // namespace polis
