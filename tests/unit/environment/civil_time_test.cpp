#include "environment/civil_time.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace polis {
namespace {

int64_t utc(const char* time, const char* zone, std::string& error) {
  auto t = parseCivilTime(time, error);
  if (!t) return INT64_MIN;
  return civilToUtc(*t, zone, error).value_or(INT64_MIN);
}

TEST(CivilTime, ParsesIsoLocalTimes) {
  std::string error;
  auto t = parseCivilTime("2024-06-21T20:30", error);
  ASSERT_TRUE(t) << error;
  EXPECT_EQ(t->year, 2024);
  EXPECT_EQ(t->month, 6);
  EXPECT_EQ(t->day, 21);
  EXPECT_DOUBLE_EQ(t->hourOfDay(), 20.5);
  t = parseCivilTime("2024-02-29 06:07:08", error);
  ASSERT_TRUE(t) << error;
  EXPECT_EQ(t->second, 8);
}

TEST(CivilTime, RejectsBadTimesWithColumn) {
  std::string error;
  EXPECT_FALSE(parseCivilTime("2024-06-21X20:30", error));
  EXPECT_NE(error.find("column 11"), std::string::npos) << error;
  EXPECT_FALSE(parseCivilTime("2023-02-29T10:00", error));
  EXPECT_NE(error.find("no such date"), std::string::npos) << error;
  EXPECT_FALSE(parseCivilTime("2024-06-21T24:00", error));
  EXPECT_FALSE(parseCivilTime("2024-06-21T20:30Z", error));
  EXPECT_FALSE(parseCivilTime("", error));
}

TEST(CivilTime, FixedOffsets) {
  std::string error;
  EXPECT_EQ(utc("2024-06-21T20:30", "+02:00", error), 1718994600) << error;
  EXPECT_EQ(utc("2024-06-21T18:30", "UTC", error), 1718994600) << error;
  EXPECT_EQ(utc("2024-06-21T18:30", "Z", error), 1718994600) << error;
  EXPECT_EQ(utc("2024-06-21T13:00", "-0530", error), 1718994600) << error;
  EXPECT_EQ(utc("2024-06-21T20:30", "+2", error), 1718994600) << error;
  EXPECT_EQ(utc("2024-06-21T20:30", "+25:00", error), INT64_MIN);
  EXPECT_NE(error.find("+-14:00"), std::string::npos) << error;
}

// IANA rules from the system's zoneinfo: summer and winter time, the gap and the repeat.
TEST(CivilTime, IanaZones) {
  std::string error;
  if (!std::filesystem::exists(defaultZoneinfoDir() / "Europe/Berlin"))
    GTEST_SKIP() << "no zoneinfo (tzdata) installed";
  EXPECT_EQ(utc("2024-06-21T20:30", "Europe/Berlin", error), 1718994600) << error;  // CEST
  EXPECT_EQ(utc("2024-12-21T13:00", "Europe/Berlin", error), 1734782400) << error;  // CET
  EXPECT_EQ(utc("2024-06-21T14:30", "America/New_York", error), 1718994600) << error;
  // 2024-03-31 02:30 does not exist in Berlin; 2024-10-27 02:30 happens twice (CEST first).
  EXPECT_EQ(utc("2024-03-31T02:30", "Europe/Berlin", error), INT64_MIN);
  EXPECT_NE(error.find("does not exist"), std::string::npos) << error;
  EXPECT_EQ(utc("2024-10-27T02:30", "Europe/Berlin", error), 1729989000) << error;
  const char* tz_before = std::getenv("TZ");
  EXPECT_EQ(utc("2024-06-21T20:30", "Europe/Atlantis", error), INT64_MIN);
  EXPECT_NE(error.find("unknown"), std::string::npos) << error;
  EXPECT_EQ(utc("2024-06-21T20:30", "../etc/passwd", error), INT64_MIN);
  EXPECT_EQ(utc("2024-06-21T20:30", "Berlin time", error), INT64_MIN);
  EXPECT_EQ(std::getenv("TZ") == nullptr, tz_before == nullptr);  // restored
}

}  // namespace
}  // namespace polis
