#include "importers/osm_building_handler.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <osmium/osm/location.hpp>

#include "importers/footprint_geometry.hpp"
#include "importers/osm_tags.hpp"

namespace polis {
namespace {

// A hole may touch its outer ring (courtyards open at a corner): vertices this close to it
// still count as inside.
constexpr double kHoleBoundaryToleranceM = 0.05;
// Below this a ring has no usable interior; OSM coordinates are only good to about 1 cm anyway.
constexpr double kMinRingAreaM2 = 1e-3;
// A failed area usually has one cause; more than this many reasons only repeat it.
constexpr int kMaxReasonsPerArea = 3;

std::string formatLocation(osmium::Location location) {
  if (!location.valid()) return "(unknown location)";
  char text[64];
  std::snprintf(text, sizeof text, "(lat %.7f, lon %.7f)", location.lat_without_check(),
                location.lon_without_check());
  return text;
}

}  // namespace

std::string AreaProblemCollector::take(osmium::object_id_type area_id) {
  const auto it = m_reasons.find(area_id);
  if (it == m_reasons.end()) return {};
  std::string reasons = std::move(it->second);
  m_reasons.erase(it);
  return reasons;
}

void AreaProblemCollector::note(const std::string& reason) {
  std::string& reasons = m_reasons[osmium::object_id_to_area_id(m_object_id, m_object_type)];
  // The assembler reports a crossing once per segment pair touching it; say it once.
  if (reasons.find(reason) != std::string::npos) return;
  const auto count = std::count(reasons.begin(), reasons.end(), ';');
  if (reasons.empty()) {
    reasons = reason;
  } else if (count + 1 < kMaxReasonsPerArea) {
    reasons += "; " + reason;
  } else if (count + 1 == kMaxReasonsPerArea) {
    reasons += "; ...";
  }
}

void AreaProblemCollector::report_intersection(osmium::object_id_type way1_id, osmium::Location,
                                               osmium::Location, osmium::object_id_type way2_id,
                                               osmium::Location, osmium::Location,
                                               osmium::Location intersection) {
  note(way1_id == way2_id ? "way " + std::to_string(way1_id) + " intersects itself at " +
                                formatLocation(intersection)
                          : "ways " + std::to_string(way1_id) + " and " + std::to_string(way2_id) +
                                " cross at " + formatLocation(intersection));
}

void AreaProblemCollector::report_ring_not_closed(const osmium::NodeRef& nr, const osmium::Way*) {
  note("ring not closed at node " + std::to_string(nr.ref()));
}

void AreaProblemCollector::report_duplicate_segment(const osmium::NodeRef& nr1,
                                                    const osmium::NodeRef& nr2) {
  note("duplicate segment between nodes " + std::to_string(nr1.ref()) + " and " +
       std::to_string(nr2.ref()));
}

void AreaProblemCollector::report_overlapping_segment(const osmium::NodeRef& nr1,
                                                      const osmium::NodeRef& nr2) {
  note("overlapping segments at nodes " + std::to_string(nr1.ref()) + " and " +
       std::to_string(nr2.ref()));
}

void AreaProblemCollector::report_role_should_be_outer(osmium::object_id_type way_id,
                                                       osmium::Location, osmium::Location) {
  note("member way " + std::to_string(way_id) + " should have role outer");
}

void AreaProblemCollector::report_role_should_be_inner(osmium::object_id_type way_id,
                                                       osmium::Location, osmium::Location) {
  note("member way " + std::to_string(way_id) + " should have role inner");
}

void AreaProblemCollector::report_way_in_multiple_rings(const osmium::Way& way) {
  note("way " + std::to_string(way.id()) + " is part of more than one ring");
}

void AreaProblemCollector::report_invalid_location(osmium::object_id_type way_id,
                                                   osmium::object_id_type node_id) {
  // Building ways with missing nodes are reported by OsmBuildingHandler::way(); relations are
  // dropped by the assembler without an area, so they are reported here, once each.
  if (m_object_type != osmium::item_type::relation || m_object_id == m_last_missing_relation) {
    return;
  }
  m_last_missing_relation = m_object_id;
  m_diagnostics.warn("missing-nodes", m_file_label + " relation " + std::to_string(m_object_id),
                     "member way " + std::to_string(way_id) + " lacks the location of node " +
                         std::to_string(node_id) + "; relation skipped");
}

OsmBuildingHandler::OsmBuildingHandler(std::string file_label, std::optional<GeoPoint> origin,
                                       AreaProblemCollector& problems, Diagnostics& diagnostics)
    : m_file_label(std::move(file_label)), m_problems(problems), m_diagnostics(diagnostics) {
  if (origin) m_frame.emplace(*origin);
}

std::string OsmBuildingHandler::where(bool is_way, int64_t id) const {
  return m_file_label + (is_way ? " way " : " relation ") + std::to_string(id);
}

std::optional<GeoPoint> OsmBuildingHandler::origin() const {
  if (!m_frame) return std::nullopt;
  return m_frame->origin();
}

void OsmBuildingHandler::way(const osmium::Way& way) {
  if (!isBuildingOrPart(way.tags())) return;
  const auto& nodes = way.nodes();
  std::size_t missing = 0;
  osmium::object_id_type first_missing = 0;
  for (const auto& nr : nodes) {
    if (!nr.location().valid()) {
      if (missing++ == 0) first_missing = nr.ref();
    }
  }
  if (missing > 0) {
    m_diagnostics.warn("missing-nodes", where(true, way.id()),
                       std::to_string(missing) + " of " + std::to_string(nodes.size()) +
                           " node locations are not in the file (first: node " +
                           std::to_string(first_missing) + "); skipped");
    return;
  }
  if (nodes.size() < 2) {
    // Before ends_have_same_location(), which reads both ends of the node list.
    m_diagnostics.warn("bad-geometry", where(true, way.id()),
                       "way has " + std::to_string(nodes.size()) + " node" +
                           (nodes.size() == 1 ? "" : "s") + ", too few for a ring; skipped");
  } else if (!way.ends_have_same_location()) {
    m_diagnostics.warn("bad-geometry", where(true, way.id()),
                       "way is not closed (" + std::to_string(nodes.size()) + " nodes); skipped");
  } else if (nodes.size() < 4) {
    m_diagnostics.warn("bad-geometry", where(true, way.id()),
                       "closed way has only " + std::to_string(nodes.size()) +
                           " nodes, too few for a ring; skipped");
  } else if (way.tags().has_tag("area", "no")) {
    m_diagnostics.warn("bad-tag", where(true, way.id()), "area=\"no\" on a building; skipped");
  }
}

void OsmBuildingHandler::area(const osmium::Area& area) {
  if (!isBuildingOrPart(area.tags())) return;
  const std::string where = this->where(area.from_way(), area.orig_id());
  const std::string reasons = m_problems.take(area.id());
  try {
    if (area.num_rings().first == 0) {
      m_diagnostics.warn("bad-geometry", where,
                         "area could not be assembled" +
                             (reasons.empty() ? std::string() : " (" + reasons + ")") +
                             "; skipped");
      return;
    }
    // Assembled despite problems (most often a member's role that contradicts its geometry):
    // the rings are drawn as the geometry has them, and the mapper learns why.
    if (!reasons.empty())
      m_diagnostics.warn("bad-geometry", where,
                         "assembled with problems (" + reasons + "); drawn as the geometry says");
    convertArea(area, where);
  } catch (const osmium::invalid_location&) {
    m_diagnostics.warn("missing-nodes", where, "a ring has nodes without location; skipped");
  } catch (const std::exception& e) {
    m_diagnostics.warn("bad-geometry", where, std::string(e.what()) + "; skipped");
  }
}

void OsmBuildingHandler::convertArea(const osmium::Area& area, const std::string& where) {
  if (!m_frame) {
    const osmium::Box box = area.envelope();
    m_frame.emplace(GeoPoint{0.5 * (box.bottom_left().lat() + box.top_right().lat()),
                             0.5 * (box.bottom_left().lon() + box.top_right().lon()), 0.0});
  }

  BuildingRecord record;
  record.osm_type = area.from_way() ? OsmType::Way : OsmType::Relation;
  record.osm_id = area.orig_id();
  for (const auto& outer : area.outer_rings()) {
    Polygon polygon;
    if (!convertRing(outer, true, polygon.outer)) {
      m_diagnostics.warn("degenerate-ring", where,
                         "outer ring has fewer than 3 distinct points or no area; skipped");
      continue;
    }
    for (const auto& inner : area.inner_rings(outer)) {
      Ring hole;
      if (convertRing(inner, false, hole)) {
        // A hole reaching outside its outer ring would be drawn as walls of a second solid
        // (mappers' role mistakes): dropped, so the outline stands as mapped.
        const Polygon shell{polygon.outer, {}};
        const bool inside = std::all_of(hole.begin(), hole.end(), [&](glm::dvec2 p) {
          return pointInPolygon(shell, p, kHoleBoundaryToleranceM);
        });
        if (inside) {
          polygon.holes.push_back(std::move(hole));
        } else {
          m_diagnostics.warn("bad-geometry", where,
                             "inner ring (first node " + std::to_string(inner.front().ref()) +
                                 ") reaches outside its outer ring; inner ring dropped");
        }
      } else {
        m_diagnostics.warn("degenerate-ring", where,
                           "inner ring has fewer than 3 distinct points or no area; skipped");
      }
    }
    record.polygons.push_back(std::move(polygon));
  }
  if (record.polygons.empty()) return;

  applyBuildingTags(area.tags(), record, where, m_diagnostics);
  m_buildings.push_back(std::move(record));
}

bool OsmBuildingHandler::convertRing(const osmium::NodeRefList& nodes, bool outer, Ring& ring) {
  ring.clear();
  ring.reserve(nodes.size());
  osmium::Location previous;
  for (const auto& nr : nodes) {
    const osmium::Location location = nr.location();
    if (!location.valid()) throw osmium::invalid_location{"invalid location"};
    if (location == previous) continue;
    previous = location;
    ring.push_back(m_frame->toLocal2d(location.lat_without_check(), location.lon_without_check()));
  }
  // The assembler repeats the first point at the end; Ring is implicitly closed.
  if (ring.size() > 1 && nodes.front().location() == previous) ring.pop_back();
  if (ring.size() < 3) return false;
  const double area = signedArea(ring);
  if (std::abs(area) < kMinRingAreaM2) return false;
  if ((area > 0) != outer) std::reverse(ring.begin(), ring.end());
  return true;
}

}  // namespace polis
