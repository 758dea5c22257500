#pragma once
// Void filling for DEM grids (SRTM holes over steep slopes and water, nodata in GeoTIFFs).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace polis {

// Fills every cell whose `is_void` flag is set from the nearest valid cells along its row and
// its column (left, right, up, down): where a row or column has valid cells on both sides, the
// complete pairs are averaged with inverse-distance weights, which is linear interpolation
// along each pair and so reproduces a plane exactly; where only one side exists (voids at the
// edge), the sides found are inverse-distance weighted. Cells with no valid cell on their row
// or column are filled by further passes from the cells filled before. `values` holds
// width × height floats row-major; flags of filled cells are cleared. Returns the number of
// cells filled; a grid without any valid cell is left unchanged (returns 0).
std::size_t fillVoids(std::vector<float>& values, int width, int height,
                      std::vector<uint8_t>& is_void);

}  // namespace polis
