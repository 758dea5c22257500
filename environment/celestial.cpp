#include "environment/celestial.hpp"

#include <libnova/julian_day.h>
#include <libnova/lunar.h>
#include <libnova/precession.h>
#include <libnova/refraction.h>
#include <libnova/solar.h>
#include <libnova/transform.h>

#include <cmath>

namespace polis {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kUnixEpochJd = 2440587.5;
constexpr double kStandardPressureHpa = 1010.0;
constexpr double kStandardTemperatureC = 10.0;
// The moon's mean equatorial horizontal parallax: seen from the surface rather than the Earth's
// centre it stands up to ~0.95 deg lower.
constexpr double kMoonParallaxDeg = 0.9507;

SkyPosition horizontal(const ln_equ_posn& equ, double latitude_deg, double longitude_deg, double jd) {
  ln_equ_posn object = equ;
  ln_lnlat_posn observer{longitude_deg, latitude_deg};
  ln_hrz_posn hrz{};
  ln_get_hrz_from_equ(&object, &observer, jd, &hrz);
  // libnova counts azimuth from the south, westwards.
  SkyPosition p;
  p.azimuth_deg = std::fmod(hrz.az + 180.0, 360.0);
  p.elevation_deg = hrz.alt;
  return p;
}

void refract(SkyPosition& p) {
  // Below about -2 deg refraction formulas diverge; nothing is seen there anyway.
  if (p.elevation_deg > -2.0)
    p.elevation_deg += ln_get_refraction_adj(p.elevation_deg, kStandardPressureHpa, kStandardTemperatureC);
}

}  // namespace

SunMoon sunMoonAt(double latitude_deg, double longitude_deg, int64_t unix_seconds) {
  // UT stands in for TT: Delta-T (~69 s in 2024) moves the sun by under 0.01 deg.
  const double jd = kUnixEpochJd + double(unix_seconds) / 86400.0;
  SunMoon result;
  // libnova's VSOP87 sun is referred to the J2000 equinox; the hour angle is of date, so
  // precess (0.33 deg by 2024, all of it in azimuth otherwise).
  ln_equ_posn sun_j2000{}, sun{};
  ln_get_solar_equ_coords(jd, &sun_j2000);
  ln_get_equ_prec(&sun_j2000, jd, &sun);
  result.sun = horizontal(sun, latitude_deg, longitude_deg, jd);
  refract(result.sun);

  ln_equ_posn moon{};
  ln_get_lunar_equ_coords(jd, &moon);
  result.moon = horizontal(moon, latitude_deg, longitude_deg, jd);
  result.moon.elevation_deg -= kMoonParallaxDeg * std::cos(result.moon.elevation_deg * kPi / 180.0);
  refract(result.moon);
  result.moon_illuminated = ln_get_lunar_disk(jd);
  return result;
}

glm::vec3 directionEnu(const SkyPosition& position) {
  const double az = position.azimuth_deg * kPi / 180.0;
  const double el = position.elevation_deg * kPi / 180.0;
  return glm::vec3(float(std::sin(az) * std::cos(el)), float(std::cos(az) * std::cos(el)),
                   float(std::sin(el)));
}

}  // namespace polis
