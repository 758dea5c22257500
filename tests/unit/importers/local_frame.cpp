#include "importers/local_frame.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace polis {
namespace {

const GeoPoint kAachen{50.7753, 6.0839, 170.0};

TEST(LocalFrame, OriginMapsToZero) {
  const LocalFrame frame(kAachen);
  const glm::dvec3 p = frame.toLocal(kAachen);
  EXPECT_NEAR(glm::length(p), 0.0, 1e-6);
  const glm::dvec2 q = frame.toLocal2d(kAachen.lat_deg, kAachen.lon_deg);
  EXPECT_NEAR(glm::length(q), 0.0, 1e-6);
}

TEST(LocalFrame, AxesAreEastNorthUp) {
  const LocalFrame frame(kAachen);
  // 0.001 deg of latitude is about 111.2 m; of longitude at 50.8 N about 70.4 m.
  const glm::dvec2 north = frame.toLocal2d(kAachen.lat_deg + 0.001, kAachen.lon_deg);
  EXPECT_NEAR(north.x, 0.0, 0.01);
  EXPECT_NEAR(north.y, 111.2, 0.3);
  const glm::dvec2 east = frame.toLocal2d(kAachen.lat_deg, kAachen.lon_deg + 0.001);
  EXPECT_NEAR(east.x, 70.4, 0.3);
  EXPECT_NEAR(east.y, 0.0, 0.01);
  const glm::dvec3 up = frame.toLocal({kAachen.lat_deg, kAachen.lon_deg, kAachen.alt_m + 25.0});
  EXPECT_NEAR(up.z, 25.0, 1e-6);
}

TEST(LocalFrame, RoundTrip) {
  const LocalFrame frame(kAachen);
  const GeoPoint p{50.79, 6.12, 210.0};
  const GeoPoint back = frame.toGeo(frame.toLocal(p));
  EXPECT_NEAR(back.lat_deg, p.lat_deg, 1e-9);
  EXPECT_NEAR(back.lon_deg, p.lon_deg, 1e-9);
  EXPECT_NEAR(back.alt_m, p.alt_m, 1e-6);
}

TEST(LocalFrame, Movable) {
  LocalFrame a(kAachen);
  LocalFrame b(std::move(a));
  EXPECT_DOUBLE_EQ(b.origin().lat_deg, kAachen.lat_deg);
  LocalFrame c({0, 0, 0});
  c = std::move(b);
  EXPECT_NEAR(glm::length(c.toLocal(kAachen)), 0.0, 1e-6);
}

}  // namespace
}  // namespace polis
