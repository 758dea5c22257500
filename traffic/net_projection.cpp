#include "traffic/net_projection.hpp"

#include <GeographicLib/UTMUPS.hpp>

#include <charconv>
#include <fstream>
#include <regex>

namespace polis {
namespace {

std::optional<std::string> attribute(const std::string& element, const std::string& name) {
  const std::regex pattern(name + "=\"([^\"]*)\"");
  std::smatch m;
  if (!std::regex_search(element, m, pattern)) return std::nullopt;
  return m[1].str();
}

}  // namespace

std::optional<NetLocation> parseNetLocation(const std::string& element, std::string& error) {
  const auto offset = attribute(element, "netOffset");
  const auto proj = attribute(element, "projParameter");
  if (!offset || !proj) {
    error = "<location> lacks netOffset or projParameter";
    return std::nullopt;
  }
  NetLocation location;
  location.proj = *proj;
  if (std::sscanf(offset->c_str(), "%lf,%lf", &location.net_offset.x, &location.net_offset.y) != 2) {
    error = "netOffset \"" + *offset + "\" is not two numbers";
    return std::nullopt;
  }
  std::smatch m;
  if (!std::regex_search(*proj, std::regex("\\+proj=utm(\\s|$)")) ||
      !std::regex_search(*proj, m, std::regex("\\+zone=([0-9]+)"))) {
    error = "projection \"" + *proj + "\" is not UTM (netconvert's default for OSM input)";
    return std::nullopt;
  }
  const std::string zone = m[1].str();
  // from_chars: a zone of twenty digits is an error to report, not an exception.
  if (std::from_chars(zone.data(), zone.data() + zone.size(), location.utm_zone).ec != std::errc{} ||
      location.utm_zone < 1 || location.utm_zone > 60) {
    error = "UTM zone " + zone.substr(0, 12) + " outside 1..60";
    return std::nullopt;
  }
  if (const auto boundary = attribute(element, "convBoundary"))
    std::sscanf(boundary->c_str(), "%lf,%lf,%lf,%lf", &location.boundary_min.x, &location.boundary_min.y,
                &location.boundary_max.x, &location.boundary_max.y);
  location.north = proj->find("+south") == std::string::npos;
  return location;
}

std::optional<NetLocation> readNetLocation(const std::filesystem::path& net_file, std::string& error) {
  std::ifstream in(net_file);
  if (!in) {
    error = "cannot open";
    return std::nullopt;
  }
  // <location> comes before the first edge; a few kilobytes hold it.
  std::string head(16384, '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(std::size_t(in.gcount()));
  const auto start = head.find("<location ");
  const auto end = start == std::string::npos ? start : head.find("/>", start);
  if (end == std::string::npos) {
    error = "no <location> element near the start";
    return std::nullopt;
  }
  return parseNetLocation(head.substr(start, end - start), error);
}

NetProjection::NetProjection(NetLocation location, GeoPoint origin)
    : m_location(std::move(location)), m_frame(origin) {}

GeoPoint NetProjection::toGeo(glm::dvec2 net) const {
  const glm::dvec2 utm = net - m_location.net_offset;
  GeoPoint p;
  GeographicLib::UTMUPS::Reverse(m_location.utm_zone, m_location.north, utm.x, utm.y, p.lat_deg, p.lon_deg);
  return p;
}

glm::dvec2 NetProjection::toLocal(glm::dvec2 net) const {
  const GeoPoint p = toGeo(net);
  return m_frame.toLocal2d(p.lat_deg, p.lon_deg);
}

}  // namespace polis
