#pragma once
// Building records handed over while the OSM file is still being read (tile streaming,
// scene/tile_streamer.hpp). The second pass reads nodes, then ways: once the first building
// way arrives every node location is known, and each decoded block's buildings can be built.
#include <functional>
#include <span>

#include "importers/building_record.hpp"
#include "importers/local_bounds.hpp"
#include "importers/local_frame.hpp"

namespace polis {

struct OsmBuildingBatch {
  GeoPoint origin;  // the local frame of the records; fixed from the first batch on
  // Every node location read so far, in the local frame (all of them once ways are read):
  // the city lies inside, so it bounds the terrain a provisional build needs.
  LocalBounds node_bounds;
  // Buildings assembled from the latest decoded block (closed ways, and multipolygon
  // relations whose last member way was in it), in file order. Provisional: the import result
  // drops duplicate outlines and outlines replaced by parts and adds facade hints afterwards.
  // Valid during the call only.
  std::span<const BuildingRecord> records;
  bool last = false;  // the way section ended: no more buildings follow
};

// Called on the import thread; must not throw.
using OsmBuildingStream = std::function<void(const OsmBuildingBatch& batch)>;

}  // namespace polis
