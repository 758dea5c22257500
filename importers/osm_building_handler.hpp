#pragma once
// libosmium handler that turns building ways and assembled areas into BuildingRecords.
// Internal to the OSM importer (osm_import.cpp drives it); needs libosmium headers.
#include <cstdint>
#include <optional>
#include <osmium/area/problem_reporter.hpp>
#include <osmium/handler.hpp>
#include <osmium/osm/area.hpp>
#include <osmium/osm/way.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "importers/building_record.hpp"
#include "importers/diagnostics.hpp"
#include "importers/local_frame.hpp"

namespace polis {

// Collects the assembler's complaints per object so that a failed area can be reported with the
// reason, while harmless remarks on areas that did assemble stay silent.
class AreaProblemCollector : public osmium::area::ProblemReporter {
 public:
  AreaProblemCollector(std::string file_label, Diagnostics& diagnostics)
      : m_file_label(std::move(file_label)), m_diagnostics(diagnostics) {}

  // Reasons noted for the area with this id (osmium area id), removed from the collector.
  std::string take(osmium::object_id_type area_id);

  void report_intersection(osmium::object_id_type way1_id, osmium::Location way1_seg_start,
                           osmium::Location way1_seg_end, osmium::object_id_type way2_id,
                           osmium::Location way2_seg_start, osmium::Location way2_seg_end,
                           osmium::Location intersection) override;
  void report_ring_not_closed(const osmium::NodeRef& nr, const osmium::Way* way) override;
  void report_duplicate_segment(const osmium::NodeRef& nr1, const osmium::NodeRef& nr2) override;
  void report_overlapping_segment(const osmium::NodeRef& nr1, const osmium::NodeRef& nr2) override;
  void report_role_should_be_outer(osmium::object_id_type way_id, osmium::Location seg_start,
                                   osmium::Location seg_end) override;
  void report_role_should_be_inner(osmium::object_id_type way_id, osmium::Location seg_start,
                                   osmium::Location seg_end) override;
  void report_way_in_multiple_rings(const osmium::Way& way) override;
  void report_invalid_location(osmium::object_id_type way_id,
                               osmium::object_id_type node_id) override;

 private:
  void note(const std::string& reason);

  std::string m_file_label;
  Diagnostics& m_diagnostics;
  std::unordered_map<osmium::object_id_type, std::string> m_reasons;
  osmium::object_id_type m_last_missing_relation = 0;
};

class OsmBuildingHandler : public osmium::handler::Handler {
 public:
  // `origin` unset: the frame is built about the centre of the first building's bounding box.
  OsmBuildingHandler(std::string file_label, std::optional<GeoPoint> origin,
                     AreaProblemCollector& problems, Diagnostics& diagnostics);

  // Building ways only: reports those that cannot become areas (missing nodes, not closed).
  void way(const osmium::Way& way);
  // Areas from the assembler (closed ways and multipolygon relations, building-filtered).
  void area(const osmium::Area& area);

  std::string where(bool is_way, int64_t id) const;
  std::optional<GeoPoint> origin() const;
  std::vector<BuildingRecord>& buildings() { return m_buildings; }

 private:
  bool convertRing(const osmium::NodeRefList& nodes, bool outer, Ring& ring);
  void convertArea(const osmium::Area& area, const std::string& where);

  std::string m_file_label;
  std::optional<LocalFrame> m_frame;
  AreaProblemCollector& m_problems;
  Diagnostics& m_diagnostics;
  std::vector<BuildingRecord> m_buildings;
};

}  // namespace polis
