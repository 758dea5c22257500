#pragma once
// WGS84 <-> local east-north-up metres about a scene origin (GeographicLib LocalCartesian).
#include <memory>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace polis {

struct GeoPoint {
  double lat_deg = 0;
  double lon_deg = 0;
  double alt_m = 0;
};

class LocalFrame {
 public:
  explicit LocalFrame(GeoPoint origin);
  ~LocalFrame();
  LocalFrame(LocalFrame&&) noexcept;
  LocalFrame& operator=(LocalFrame&&) noexcept;

  const GeoPoint& origin() const { return m_origin; }
  // x east, y north, z up, metres.
  glm::dvec3 toLocal(const GeoPoint& p) const;
  glm::dvec2 toLocal2d(double lat_deg, double lon_deg) const;
  GeoPoint toGeo(const glm::dvec3& local) const;

 private:
  struct Impl;
  GeoPoint m_origin;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace polis
