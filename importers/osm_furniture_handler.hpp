#pragma once
// libosmium handler that collects street furniture nodes (importers/furniture_record.hpp) in the
// same pass as the buildings, streets and trees. Internal to the OSM importer. Positions stay in
// WGS84 during the pass and are converted in finish(), like the trees.
#include <vector>

#include <osmium/handler.hpp>
#include <osmium/osm/node.hpp>

#include "importers/furniture_record.hpp"
#include "importers/local_frame.hpp"

namespace polis {

class OsmFurnitureHandler : public osmium::handler::Handler {
 public:
  void node(const osmium::Node& node);

  // Converts to `frame` and moves the records into `furniture`.
  void finish(const LocalFrame& frame, std::vector<FurnitureRecord>& furniture);

 private:
  std::vector<FurnitureRecord> m_furniture;  // positions (lat, lon) until finish()
};

}  // namespace polis
