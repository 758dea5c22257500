#pragma once
// The sea from natural=coastline ways (importers/area_record.hpp CoastlineRecord), clipped to a
// scene extent. OSM draws coastlines with the land on the left: coastline pieces are joined
// end to end into chains; chains crossing the extent are closed along its border on their
// right-hand side, closed chains are islands (counter-clockwise) or enclosed sea (clockwise).
#include <cstddef>
#include <vector>

#include "importers/area_record.hpp"
#include "importers/building_record.hpp"
#include "importers/diagnostics.hpp"
#include "importers/local_bounds.hpp"

namespace polis {

struct SeaResult {
  std::vector<Polygon> polygons;  // outer rings counter-clockwise, holes (islands) clockwise
  std::size_t chains = 0;         // coastline chains after joining, open and closed
  std::size_t open_chains = 0;    // chains that do not close (they cross the extent or end)
};

// Never throws. Problems go to `diagnostics` under "coastline", where = "way <id>" (the first
// way of the chain): a chain that ends inside the extent (an extract cut it off) is extended
// straight to the nearest edge; a chain whose sea side contradicts the others is left out.
// Without any chain crossing the extent, the whole extent is sea when its centre lies on the
// sea side of the nearest coastline, else land (islands cut out either way).
SeaResult seaPolygons(const std::vector<CoastlineRecord>& coastlines, const LocalBounds& extent,
                      Diagnostics& diagnostics);

}  // namespace polis
