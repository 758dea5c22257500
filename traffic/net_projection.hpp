#pragma once
// SUMO network coordinates to the scene's local frame, exactly: netconvert projects OSM's
// WGS84 to UTM and shifts by the net's offset (<location netOffset projParameter> of the
// .net.xml); undoing both (GeographicLib's UTM) gives WGS84, and the scene's LocalFrame gives
// local metres. Nothing is fitted, so a vehicle on a lane is where that lane's OSM way is.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <glm/vec2.hpp>

#include "importers/local_frame.hpp"

namespace polis {

struct NetLocation {
  glm::dvec2 net_offset{0};  // added to UTM metres by netconvert
  int utm_zone = 0;
  bool north = true;
  std::string proj;  // as the net file says
  glm::dvec2 boundary_min{0}, boundary_max{0};  // convBoundary: the network's extent in the net
};

// The <location> element of a .net.xml; nullopt with `error` (no element, a projection other
// than UTM, malformed numbers).
std::optional<NetLocation> readNetLocation(const std::filesystem::path& net_file, std::string& error);
std::optional<NetLocation> parseNetLocation(const std::string& location_element, std::string& error);

class NetProjection {
 public:
  // `origin`: the scene's (its LocalFrame's origin).
  NetProjection(NetLocation location, GeoPoint origin);
  // SUMO x, y (metres in the net) to local east-north metres.
  glm::dvec2 toLocal(glm::dvec2 net) const;
  GeoPoint toGeo(glm::dvec2 net) const;

 private:
  NetLocation m_location;
  LocalFrame m_frame;
};

}  // namespace polis
