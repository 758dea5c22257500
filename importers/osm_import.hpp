#pragma once
// OSM import (libosmium): .osm, .osm.pbf, .osm.bz2 -> BuildingRecords in the local frame.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "importers/building_record.hpp"
#include "importers/diagnostics.hpp"
#include "importers/local_frame.hpp"

namespace polis {

// Thrown only when the input is unusable as a whole (missing file, unknown format, not OSM).
// Truncated or partly broken files import what they can and report warnings instead.
class OsmImportError : public std::runtime_error {
 public:
  OsmImportError(const std::filesystem::path& file, const std::string& what)
      : std::runtime_error(file.string() + ": " + what) {}
};

struct OsmImportOptions {
  // Scene origin; when unset the centre of the file's header bbox (or of the data) is used.
  std::optional<GeoPoint> origin;
  // Called from the import thread with the share of the file read so far (0..1).
  std::function<void(double)> progress;
};

struct OsmImportResult {
  GeoPoint origin;                        // origin the local frame was built about
  std::vector<BuildingRecord> buildings;  // outlines and parts; see BuildingRecord::is_part
  std::size_t outlines_replaced_by_parts = 0;  // outlines dropped because parts cover them
  double parse_seconds = 0;
  bool truncated = false;  // the reader hit an error and stopped early
};

// Reads buildings from `file`. Outlines that contain building:part areas are removed from the
// result (Simple 3D Buildings: parts replace the outline's volume, never both drawn).
OsmImportResult importOsmBuildings(const std::filesystem::path& file,
                                   const OsmImportOptions& options, Diagnostics& diagnostics);

// Human-readable summary: buildings, parts, roofs by shape, warnings by kind.
std::string importSummary(const OsmImportResult& result, const Diagnostics& diagnostics);

}  // namespace polis
