#pragma once
// Tile streaming: import -> city generation -> GPU upload in square tiles, overlapping the
// parse. The OSM import runs on a worker thread and buckets building records into tiles
// (city/city_tiles.hpp) as the way section is read; this thread generates each full tile with
// provisional heights and hands it to options.on_tile_piece at once. When the file is read,
// the stages of loadCity run on the final records, and only tiles whose records or bases
// changed (outlines replaced by parts, duplicates, heights from neighbours that came later,
// facade hints) are regenerated and replaced, so the result equals the one-shot load's.
#include <filesystem>
#include <optional>

#include "scene/city_loader.hpp"

namespace polis {

// loadCity for options.tile_size_m > 0 with on_tile_piece set (loadCity dispatches here).
// Throws OsmImportError like loadCity. city.streaming holds the timestamps and event log.
LoadedCity loadCityTiled(const std::filesystem::path& osm, std::optional<GeoPoint> origin,
                         Diagnostics& diagnostics, const CityOptions& options);

// One line: first tile drawable vs parse end, tiles streamed and regenerated.
std::string streamingSummary(const StreamTimings& timings);

}  // namespace polis
