#pragma once
// OSM import (libosmium): .osm, .osm.pbf, .osm.bz2 -> BuildingRecords, the street graph, ground
// areas and waterways in the local frame, all from one reading of the file.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "importers/area_record.hpp"
#include "importers/building_record.hpp"
#include "importers/diagnostics.hpp"
#include "importers/facade_counts.hpp"
#include "importers/local_frame.hpp"
#include "importers/osm_stream.hpp"
#include "importers/furniture_record.hpp"
#include "importers/street_record.hpp"
#include "importers/tree_record.hpp"

namespace polis {

// Thrown only when the input is unusable as a whole (missing file, unknown format, not OSM).
// Truncated or partly broken files import what they can and report warnings instead.
class OsmImportError : public std::runtime_error {
 public:
  OsmImportError(const std::filesystem::path& file, const std::string& what)
      : std::runtime_error(file.string() + ": " + what) {}
};

struct OsmImportOptions {
  // Scene origin. When unset: the centre of the file header's bounding box; when the header has
  // none (typical for hand-written .osm), the centre of the first building's bounding box, or
  // failing that the first street, area or waterway.
  std::optional<GeoPoint> origin;
  // Called from the import thread once per decoded block with the share of the work done
  // (0..1, non-decreasing, ends with 1). The file is read twice (relations, then nodes and
  // ways); the first pass maps to [0, 0.3], the second to [0.3, 1].
  std::function<void(double)> progress;
  // When set: building records as they are assembled, block by block (osm_stream.hpp).
  OsmBuildingStream on_buildings;
};

struct OsmImportResult {
  GeoPoint origin;  // origin of the local frame; (0, 0) if the file had nothing to place
  std::vector<BuildingRecord> buildings;       // outlines and parts; see BuildingRecord::is_part
  std::size_t outlines_replaced_by_parts = 0;  // outlines dropped because parts cover them
  std::vector<StreetWay> streets;              // highway=* ways (not areas), in file order
  std::vector<StreetNode> street_nodes;   // every node a street uses; StreetWay::nodes index it
  std::vector<AreaRecord> areas;          // land use, natural, leisure, parking, water areas
  std::vector<WaterwayRecord> waterways;  // river, stream, canal, ditch, drain lines
  std::vector<CoastlineRecord> coastlines;  // natural=coastline ways, land on the left
  std::vector<TreeRecord> trees;          // natural=tree nodes
  std::vector<TreeRowRecord> tree_rows;   // natural=tree_row ways
  std::vector<FurnitureRecord> furniture;  // lamps, signals, benches, ... (furniture_record.hpp)
  FacadeTagCounts facade_counts;  // entrances and shops found and put on buildings
  double parse_seconds = 0;
  bool truncated = false;  // the reader hit an error and stopped early
};

// Reads buildings, streets, ground areas and waterways from `file` (see street_tags.hpp for
// the street and area tag rules). Outlines that contain building:part areas are removed from the
// result (Simple 3D Buildings: parts replace the outline's volume, never both drawn).
// Buildings are closed ways and multipolygon relations tagged building=* or building:part=*
// (not "no"). Problems are reported to `diagnostics`, `where` = "<file name> way|relation <id>":
//   bad-tag              value cannot be parsed (e.g. height="tall"); field left unset
//   implausible-tag      parsed but out of range or inconsistent (height<=0 or >1000 m,
//                        levels>200, min_height>=height, ...); field left unset
//   missing-nodes        node locations absent from the file; building skipped
//   bad-geometry         unclosed way, too few nodes, or the area assembler failed
//                        (self-intersection, open ring, ...); building skipped
//   degenerate-ring      ring with < 3 distinct points or no area; ring skipped
//   incomplete-relation  multipolygon member ways absent from the file; relation skipped
//   duplicate-building   building way that is also the outer ring of an imported building
//                        relation; the way is dropped, the relation kept
//   truncated-input      reader error part-way; `truncated` set, earlier data kept
// Streets, areas and waterways report the same kinds (bad-tag for e.g. maxspeed="fast",
// implausible-tag for width > 100 m or lanes > 20, missing-nodes and bad-geometry for ways
// with absent nodes or fewer than 2 distinct locations, which are skipped).
// Throws OsmImportError for a missing file, an unknown format or unreadable header.
OsmImportResult importOsm(const std::filesystem::path& file,
                                   const OsmImportOptions& options, Diagnostics& diagnostics);

// Human-readable summary: buildings, parts, roofs by shape, warnings by kind.
std::string importSummary(const OsmImportResult& result, const Diagnostics& diagnostics);

}  // namespace polis
