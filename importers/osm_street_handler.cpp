#include "importers/osm_street_handler.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <osmium/osm/location.hpp>

#include "importers/footprint_geometry.hpp"
#include "importers/area_tags.hpp"
#include "importers/street_tags.hpp"

namespace polis {
namespace {

// Below this a ring has no usable interior; OSM coordinates are only good to about 1 cm anyway.
constexpr double kMinRingAreaM2 = 1e-3;

bool is(const char* value, const char* expected) {
  return value && std::strcmp(value, expected) == 0;
}

NodeDirection directionOf(const char* value) {
  if (is(value, "forward")) return NodeDirection::Forward;
  if (is(value, "backward")) return NodeDirection::Backward;
  return NodeDirection::Both;
}

glm::dvec2 latLon(osmium::Location location) {
  return {location.lat_without_check(), location.lon_without_check()};
}

// (lat, lon) ring -> local ring without the closing point, counter-clockwise when `outer`.
bool convertRing(const LocalFrame& frame, Ring& ring, bool outer) {
  for (auto& p : ring) p = frame.toLocal2d(p.x, p.y);
  if (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
  ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
  if (ring.size() < 3) return false;
  const double area = signedArea(ring);
  if (std::abs(area) < kMinRingAreaM2) return false;
  if ((area > 0) != outer) std::reverse(ring.begin(), ring.end());
  return true;
}

}  // namespace

OsmStreetHandler::OsmStreetHandler(std::string file_label, AreaProblemCollector& problems,
                                   Diagnostics& diagnostics)
    : m_file_label(std::move(file_label)), m_problems(problems), m_diagnostics(diagnostics) {}

std::string OsmStreetHandler::where(bool is_way, int64_t id) const {
  return m_file_label + (is_way ? " way " : " relation ") + std::to_string(id);
}

void OsmStreetHandler::noteLocation(osmium::Location location) {
  if (m_first_location || !location.valid()) return;
  m_first_location = GeoPoint{location.lat_without_check(), location.lon_without_check(), 0.0};
}

void OsmStreetHandler::node(const osmium::Node& node) {
  const auto& tags = node.tags();
  if (tags.empty()) return;
  const char* highway = tags.get_value_by_key("highway");
  const char* crossing = tags.get_value_by_key("crossing");
  if (!highway && !crossing) return;
  StreetNode info;
  info.osm_id = node.id();
  info.traffic_signals = is(highway, "traffic_signals");
  info.stop = is(highway, "stop");
  info.give_way = is(highway, "give_way");
  // A signal-controlled crossing is often one node: highway=traffic_signals + crossing=*.
  if (is(highway, "crossing") || (crossing && (info.traffic_signals || !highway))) {
    info.crossing = crossingKindOf(tags);
  }
  if (info.traffic_signals) {
    info.signal_direction = directionOf(tags.get_value_by_key("traffic_signals:direction"));
  } else if (info.stop || info.give_way) {
    info.signal_direction = directionOf(tags.get_value_by_key("direction"));
  }
  if (info.traffic_signals || info.stop || info.give_way || info.crossing != CrossingKind::None) {
    m_tagged_nodes.emplace(node.id(), info);
  }
}

void OsmStreetHandler::way(const osmium::Way& way) {
  const auto& tags = way.tags();
  if (const char* highway = tags.get_value_by_key("highway")) {
    bool link = false;
    if (!roadClassOf(highway, link)) return;
    // Closed ways with area=yes are surfaces (pedestrian squares); area() takes them.
    if (is(tags.get_value_by_key("area"), "yes")) return;
    streetWay(way);
  } else if (const char* waterway = tags.get_value_by_key("waterway")) {
    if (waterwayKindOf(waterway)) waterwayWay(way);
  } else if (is(tags.get_value_by_key("natural"), "coastline")) {
    coastlineWay(way);
  }
}

bool OsmStreetHandler::usableLine(const osmium::Way& way) {
  const auto& nodes = way.nodes();
  std::size_t missing = 0;
  osmium::object_id_type first_missing = 0;
  for (const auto& nr : nodes) {
    if (!nr.location().valid() && missing++ == 0) first_missing = nr.ref();
  }
  if (missing > 0) {
    m_diagnostics.warn("missing-nodes", where(true, way.id()),
                       std::to_string(missing) + " of " + std::to_string(nodes.size()) +
                           " node locations are not in the file (first: node " +
                           std::to_string(first_missing) + "); skipped");
    return false;
  }
  const bool distinct = std::any_of(nodes.begin(), nodes.end(), [&](const osmium::NodeRef& nr) {
    return nr.location() != nodes.front().location();
  });
  if (nodes.size() < 2 || !distinct) {
    m_diagnostics.warn("bad-geometry", where(true, way.id()),
                       "line has " + std::to_string(nodes.size()) +
                           (nodes.size() < 2 ? " node" : " nodes at one location") +
                           ", needs 2 distinct; skipped");
    return false;
  }
  noteLocation(nodes.front().location());
  return true;
}

uint32_t OsmStreetHandler::nodeIndex(const osmium::NodeRef& node_ref, int64_t way_id) {
  const auto [it, inserted] =
      m_node_index.try_emplace(node_ref.ref(), static_cast<uint32_t>(m_nodes.size()));
  if (inserted) {
    StreetNode node;
    if (const auto tagged = m_tagged_nodes.find(node_ref.ref()); tagged != m_tagged_nodes.end()) {
      node = tagged->second;
    }
    node.osm_id = node_ref.ref();
    node.position = latLon(node_ref.location());
    m_nodes.push_back(node);
    m_node_last_way.push_back(0);
  }
  const uint32_t index = it->second;
  if (m_node_last_way[index] != way_id || inserted) {
    m_node_last_way[index] = way_id;
    ++m_nodes[index].way_count;
  }
  return index;
}

void OsmStreetHandler::streetWay(const osmium::Way& way) {
  if (!usableLine(way)) return;
  StreetWay street;
  street.osm_id = way.id();
  applyStreetTags(way.tags(), street, where(true, way.id()), m_diagnostics);
  street.nodes.reserve(way.nodes().size());
  for (const auto& nr : way.nodes()) {
    const uint32_t index = nodeIndex(nr, way.id());
    if (street.nodes.empty() || street.nodes.back() != index) street.nodes.push_back(index);
  }
  m_ways.push_back(std::move(street));
}

void OsmStreetHandler::waterwayWay(const osmium::Way& way) {
  if (!usableLine(way)) return;
  WaterwayRecord waterway;
  waterway.osm_id = way.id();
  applyWaterwayTags(way.tags(), waterway, where(true, way.id()), m_diagnostics);
  waterway.points.reserve(way.nodes().size());
  for (const auto& nr : way.nodes()) waterway.points.push_back(latLon(nr.location()));
  m_waterways.push_back(std::move(waterway));
}

void OsmStreetHandler::coastlineWay(const osmium::Way& way) {
  if (!usableLine(way)) return;
  CoastlineRecord coast;
  coast.osm_id = way.id();
  coast.first_node = way.nodes().front().ref();
  coast.last_node = way.nodes().back().ref();
  coast.points.reserve(way.nodes().size());
  for (const auto& nr : way.nodes()) coast.points.push_back(latLon(nr.location()));
  m_coastlines.push_back(std::move(coast));
}

void OsmStreetHandler::area(const osmium::Area& area) {
  const auto kind = areaKindOf(area.tags(), !area.from_way());
  if (!kind) return;
  const std::string where = this->where(area.from_way(), area.orig_id());
  const std::string reasons = m_problems.take(area.id());
  if (area.num_rings().first == 0) {
    m_diagnostics.warn("bad-geometry", where,
                       "area could not be assembled" +
                           (reasons.empty() ? std::string() : " (" + reasons + ")") + "; skipped");
    return;
  }
  AreaRecord record;
  record.osm_type = area.from_way() ? OsmType::Way : OsmType::Relation;
  record.osm_id = area.orig_id();
  record.kind = *kind;
  try {
    auto toRing = [](const osmium::NodeRefList& nodes) {
      Ring ring;
      ring.reserve(nodes.size());
      for (const auto& nr : nodes) {
        if (!nr.location().valid()) throw osmium::invalid_location{"invalid location"};
        ring.push_back(latLon(nr.location()));
      }
      return ring;
    };
    for (const auto& outer : area.outer_rings()) {
      Polygon polygon;
      polygon.outer = toRing(outer);
      for (const auto& inner : area.inner_rings(outer)) polygon.holes.push_back(toRing(inner));
      record.polygons.push_back(std::move(polygon));
    }
  } catch (const osmium::invalid_location&) {
    m_diagnostics.warn("missing-nodes", where, "a ring has nodes without location; skipped");
    return;
  }
  if (!record.polygons.empty() && !record.polygons.front().outer.empty()) {
    const glm::dvec2 p = record.polygons.front().outer.front();
    if (!m_first_location) m_first_location = GeoPoint{p.x, p.y, 0.0};
  }
  m_areas.push_back(std::move(record));
}

void OsmStreetHandler::finish(const LocalFrame& frame, OsmImportResult& result) {
  for (auto& node : m_nodes) node.position = frame.toLocal2d(node.position.x, node.position.y);
  for (auto& waterway : m_waterways) {
    for (auto& p : waterway.points) p = frame.toLocal2d(p.x, p.y);
  }
  for (auto& coast : m_coastlines) {
    for (auto& p : coast.points) p = frame.toLocal2d(p.x, p.y);
  }
  for (auto& area : m_areas) {
    const std::string where = this->where(area.osm_type == OsmType::Way, area.osm_id);
    std::erase_if(area.polygons, [&](Polygon& polygon) {
      if (!convertRing(frame, polygon.outer, true)) {
        m_diagnostics.warn("degenerate-ring", where,
                           "outer ring has fewer than 3 distinct points or no area; skipped");
        return true;
      }
      std::erase_if(polygon.holes, [&](Ring& hole) {
        if (convertRing(frame, hole, false)) return false;
        m_diagnostics.warn("degenerate-ring", where,
                           "inner ring has fewer than 3 distinct points or no area; skipped");
        return true;
      });
      return false;
    });
  }
  std::erase_if(m_areas, [](const AreaRecord& area) { return area.polygons.empty(); });

  result.streets = std::move(m_ways);
  result.street_nodes = std::move(m_nodes);
  result.areas = std::move(m_areas);
  result.waterways = std::move(m_waterways);
  result.coastlines = std::move(m_coastlines);
  m_tagged_nodes.clear();
  m_node_index.clear();
  m_node_last_way.clear();
}

}  // namespace polis
