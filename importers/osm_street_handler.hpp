#pragma once
// libosmium handler that collects the street graph (highway ways and their tagged nodes),
// land use / natural / leisure areas and waterway lines in the same pass as the buildings.
// Internal to the OSM importer (osm_import.cpp drives it); needs libosmium headers.
//
// Geometry is kept in WGS84 during the pass and converted once at the end: the local frame's
// origin may only be known after the pass (when it comes from the first building).
#include <cstdint>
#include <optional>
#include <osmium/handler.hpp>
#include <osmium/osm/area.hpp>
#include <osmium/osm/node.hpp>
#include <osmium/osm/way.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "importers/area_record.hpp"
#include "importers/diagnostics.hpp"
#include "importers/local_frame.hpp"
#include "importers/osm_building_handler.hpp"
#include "importers/osm_import.hpp"
#include "importers/street_record.hpp"

namespace polis {

class OsmStreetHandler : public osmium::handler::Handler {
 public:
  OsmStreetHandler(std::string file_label, AreaProblemCollector& problems,
                   Diagnostics& diagnostics);

  // Tagged nodes: signals, crossings, stop and give-way signs. Must see the nodes before the
  // ways that use them (the order of every OSM file written by the usual tools).
  void node(const osmium::Node& node);
  // highway=* ways (street graph edges), waterway=* lines and natural=coastline ways.
  void way(const osmium::Way& way);
  // Assembled areas with a ground kind (see areaKindOf).
  void area(const osmium::Area& area);

  // Centre of the first street, area or waterway seen; an origin for files that have neither
  // a header bounding box nor buildings.
  std::optional<GeoPoint> firstLocation() const { return m_first_location; }

  // Converts everything to `frame` and moves it into the street, node, area and waterway
  // fields of `result`. Rings that degenerate in metres are dropped with a warning.
  void finish(const LocalFrame& frame, OsmImportResult& result);

 private:
  std::string where(bool is_way, int64_t id) const;
  void streetWay(const osmium::Way& way);
  void waterwayWay(const osmium::Way& way);
  void coastlineWay(const osmium::Way& way);
  // False (after a warning) when the way has missing locations or fewer than 2 distinct ones.
  bool usableLine(const osmium::Way& way);
  uint32_t nodeIndex(const osmium::NodeRef& node_ref, int64_t way_id);
  void noteLocation(osmium::Location location);

  std::string m_file_label;
  AreaProblemCollector& m_problems;
  Diagnostics& m_diagnostics;
  std::optional<GeoPoint> m_first_location;

  std::unordered_map<int64_t, StreetNode> m_tagged_nodes;  // by OSM id, before any way uses them
  std::unordered_map<int64_t, uint32_t> m_node_index;      // OSM id -> index in m_nodes
  std::vector<int64_t> m_node_last_way;  // per node: last way counted in way_count
  // Positions hold (lat, lon) in degrees until finish().
  std::vector<StreetNode> m_nodes;
  std::vector<StreetWay> m_ways;
  std::vector<AreaRecord> m_areas;
  std::vector<WaterwayRecord> m_waterways;
  std::vector<CoastlineRecord> m_coastlines;
};

}  // namespace polis
