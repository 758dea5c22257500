#pragma once
// Sun and moon as seen from a place on Earth at a UTC instant (libnova: VSOP87 sun, ELP 2000
// moon, Meeus' transformations).
#include <cstdint>
#include <glm/vec3.hpp>

namespace polis {

// Compass azimuth (0 = north, 90 = east) and apparent elevation above the horizon, with
// atmospheric refraction for a standard atmosphere (1010 hPa, 10 degC): what NOAA's solar
// calculator reports.
struct SkyPosition {
  double azimuth_deg = 0;
  double elevation_deg = 0;
};

struct SunMoon {
  SkyPosition sun;
  SkyPosition moon;            // topocentric (corrected for the moon's parallax)
  double moon_illuminated = 0;  // fraction of the disc lit, 0 new .. 1 full
};

// latitude north positive, longitude east positive, both in degrees.
SunMoon sunMoonAt(double latitude_deg, double longitude_deg, int64_t unix_seconds);

// Unit vector towards the body in the local east-north-up frame (x east, y north, z up).
glm::vec3 directionEnu(const SkyPosition& position);

}  // namespace polis
