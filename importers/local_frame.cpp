#include "importers/local_frame.hpp"

#include <GeographicLib/LocalCartesian.hpp>

namespace polis {

struct LocalFrame::Impl {
  GeographicLib::LocalCartesian projection;
};

LocalFrame::LocalFrame(GeoPoint origin)
    : m_origin(origin),
      m_impl(std::make_unique<Impl>(
          Impl{GeographicLib::LocalCartesian(origin.lat_deg, origin.lon_deg, origin.alt_m)})) {}

LocalFrame::~LocalFrame() = default;
LocalFrame::LocalFrame(LocalFrame&&) noexcept = default;
LocalFrame& LocalFrame::operator=(LocalFrame&&) noexcept = default;

glm::dvec3 LocalFrame::toLocal(const GeoPoint& p) const {
  glm::dvec3 local;
  m_impl->projection.Forward(p.lat_deg, p.lon_deg, p.alt_m, local.x, local.y, local.z);
  return local;
}

glm::dvec2 LocalFrame::toLocal2d(double lat_deg, double lon_deg) const {
  // At the origin's altitude, so x/y are the horizontal ENU offsets on that tangent plane.
  glm::dvec3 local;
  m_impl->projection.Forward(lat_deg, lon_deg, m_origin.alt_m, local.x, local.y, local.z);
  return {local.x, local.y};
}

GeoPoint LocalFrame::toGeo(const glm::dvec3& local) const {
  GeoPoint p;
  m_impl->projection.Reverse(local.x, local.y, local.z, p.lat_deg, p.lon_deg, p.alt_m);
  return p;
}

}  // namespace polis
