#pragma once
// Writing elevation grids as GeoTIFF (.tif, .tiff) or ESRI ASCII grid (.asc) through GDAL: for
// cropped scene DEMs and for tests that need DEM files of known content.
#include <array>
#include <filesystem>
#include <optional>
#include <vector>

#include "importers/diagnostics.hpp"

namespace polis {

struct DemGrid {
  int width = 0;
  int height = 0;
  // GDAL convention, pixel edges: cell (col, row) spans x from gt[0] + col * gt[1] and y from
  // gt[3] + row * gt[5]; north-up grids have gt[5] < 0. No rotation terms.
  std::array<double, 6> geotransform{0, 1, 0, 0, 0, -1};
  int epsg = 4326;            // coordinate reference system of the geotransform; 0 writes none
  std::vector<float> values;  // metres, width × height, row-major, row 0 at gt[3]
  std::optional<double> nodata;
};

// Writes `grid` to `file`, the format chosen by the extension. Returns false after a
// "dem-write" warning naming the file when the grid is inconsistent or GDAL fails.
// AAIGrid needs square cells (|gt[1]| == |gt[5]|).
bool writeDem(const std::filesystem::path& file, const DemGrid& grid, Diagnostics& diagnostics);

}  // namespace polis
