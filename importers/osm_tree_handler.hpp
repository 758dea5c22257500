#pragma once
// libosmium handler that collects natural=tree nodes and natural=tree_row ways in the same pass
// as the buildings and streets. Internal to the OSM importer (osm_import.cpp drives it).
// Positions are kept in WGS84 during the pass and converted in finish(), like the streets.
#include <string>
#include <vector>

#include <osmium/handler.hpp>
#include <osmium/osm/node.hpp>
#include <osmium/osm/way.hpp>

#include "importers/diagnostics.hpp"
#include "importers/local_frame.hpp"
#include "importers/tree_record.hpp"

namespace polis {

class OsmTreeHandler : public osmium::handler::Handler {
 public:
  OsmTreeHandler(std::string file_label, Diagnostics& diagnostics);

  void node(const osmium::Node& node);  // natural=tree
  void way(const osmium::Way& way);     // natural=tree_row (needs node locations)

  // Converts to `frame` and moves the records into `trees` and `rows`.
  void finish(const LocalFrame& frame, std::vector<TreeRecord>& trees,
              std::vector<TreeRowRecord>& rows);

 private:
  TreeTags tagsOf(const osmium::TagList& tags, const std::string& where);

  std::string m_file_label;
  Diagnostics& m_diagnostics;
  std::vector<TreeRecord> m_trees;     // positions (lat, lon) until finish()
  std::vector<TreeRowRecord> m_rows;   // positions (lat, lon) until finish()
};

}  // namespace polis
