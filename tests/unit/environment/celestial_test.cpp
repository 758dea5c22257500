// Sun and moon positions against published figures.
#include "environment/celestial.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace polis {
namespace {

constexpr double kAachenLat = 50.7753, kAachenLon = 6.0839;

double angleDiff(double a, double b) {
  double d = std::fmod(a - b + 540.0, 360.0) - 180.0;
  return std::abs(d);
}

struct Expected {
  const char* when;
  int64_t unix_s;
  double azimuth_deg, elevation_deg;
};

// Reference values for Aachen (50.7753 N 6.0839 E) computed from the formulas of NOAA's
// published solar calculation spreadsheet (gml.noaa.gov/grad/solcalc/calcdetails.html: Meeus's
// algorithms with its atmospheric refraction correction), not read off the web calculator.
TEST(Celestial, SunMatchesNoaaForAachen) {
  const Expected cases[] = {
      {"2024-06-21T11:30Z", 1718969400, 176.215, 62.631},
      {"2024-06-21T18:30Z", 1718994600, 294.775, 10.265},
      {"2024-12-21T12:00Z", 1734782400, 186.193, 15.621},
      {"2024-03-20T07:00Z", 1710918000, 105.094, 12.156},
      {"2024-09-22T15:45Z", 1727019900, 249.443, 15.987},
      {"2025-01-15T09:00Z", 1736931600, 141.369, 9.608},
  };
  for (const Expected& e : cases) {
    const SunMoon s = sunMoonAt(kAachenLat, kAachenLon, e.unix_s);
    EXPECT_LT(angleDiff(s.sun.azimuth_deg, e.azimuth_deg), 0.2) << e.when << " az " << s.sun.azimuth_deg;
    EXPECT_NEAR(s.sun.elevation_deg, e.elevation_deg, 0.2) << e.when;
  }
}

// NREL's Solar Position Algorithm paper (Reda & Andreas 2004, table A5.1): Golden, Colorado,
// 2003-10-17 12:30:30 at -7 h: topocentric zenith 50.11162 deg, azimuth 194.34024 deg.
TEST(Celestial, SunMatchesNrelSpaExample) {
  const SunMoon s = sunMoonAt(39.742476, -105.1786, 1066419030);
  EXPECT_LT(angleDiff(s.sun.azimuth_deg, 194.34024), 0.2) << s.sun.azimuth_deg;
  EXPECT_NEAR(s.sun.elevation_deg, 90.0 - 50.11162, 0.2);
}

TEST(Celestial, SunBelowHorizonAtMidnightAndDirectionIsEnu) {
  const SunMoon s = sunMoonAt(kAachenLat, kAachenLon, 1734825600);  // 2024-12-22T00:00Z
  EXPECT_LT(s.sun.elevation_deg, -50.0);
  const glm::vec3 east = directionEnu({90.0, 0.0});
  EXPECT_NEAR(east.x, 1.0f, 1e-6f);
  EXPECT_NEAR(east.y, 0.0f, 1e-6f);
  const glm::vec3 d = directionEnu({200.0, 30.0});
  EXPECT_NEAR(glm::length(d), 1.0f, 1e-6f);
  EXPECT_NEAR(d.z, 0.5f, 1e-6f);
  EXPECT_LT(d.y, 0.0f);  // south-ish
}

// Full moon 2024-06-22 01:08 UTC and new moon 2024-06-06 12:38 UTC (USNO phases). Near local
// midnight the full moon stands due south, low in June: near the 2024 major lunar standstill its
// declination is about -28 deg, so it culminates near 90 - 50.8 - 28 = 11 deg (less parallax).
TEST(Celestial, MoonPhaseAndPosition) {
  const SunMoon full = sunMoonAt(kAachenLat, kAachenLon, 1719014880);
  EXPECT_GT(full.moon_illuminated, 0.98);
  EXPECT_LT(angleDiff(full.moon.azimuth_deg, 180.0), 20.0) << full.moon.azimuth_deg;
  EXPECT_NEAR(full.moon.elevation_deg, 10.5, 2.0);
  const SunMoon new_moon = sunMoonAt(kAachenLat, kAachenLon, 1717677480);
  EXPECT_LT(new_moon.moon_illuminated, 0.02);
  // New moon: next to the sun in the sky.
  const float separation = glm::degrees(std::acos(glm::dot(directionEnu(new_moon.moon), directionEnu(new_moon.sun))));
  EXPECT_LT(separation, 8.0f);
}

}  // namespace
}  // namespace polis
