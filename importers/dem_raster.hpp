#pragma once
// One DEM raster held in memory, with the mapping between WGS84 and its pixel grid. Private to
// importers/dem_*.cpp: the public face is DemMosaic (dem_reader.hpp).
#include <array>
#include <filesystem>
#include <glm/vec2.hpp>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "importers/diagnostics.hpp"
#include "importers/local_bounds.hpp"
#include "importers/local_frame.hpp"

class OGRCoordinateTransformation;

namespace polis {

struct CoordinateTransformDeleter {
  void operator()(OGRCoordinateTransformation* transform) const;
};
using CoordinateTransformPtr =
    std::unique_ptr<OGRCoordinateTransformation, CoordinateTransformDeleter>;

struct DemRaster {
  std::string name;  // file name, for messages
  int width = 0;
  int height = 0;
  std::vector<float> values;  // metres, row-major, row 0 at the geotransform origin; no voids
  // GDAL convention for the window held in `values`: pixel-edge coordinates, so the centre of
  // cell (col, row) is at gt[0] + (col + 0.5) * gt[1], gt[3] + (row + 0.5) * gt[5].
  std::array<double, 6> geotransform{};
  // WGS84 lon/lat <-> the raster's CRS; both null when the raster is WGS84 lon/lat itself.
  CoordinateTransformPtr to_raster;
  CoordinateTransformPtr to_wgs84;
  // OGRCoordinateTransformation objects must not be used from two threads at once.
  mutable std::mutex transform_mutex;
  double cell_size_m = 0;  // finer of the two cell sides near the raster's centre

  float at(int col, int row) const { return values[static_cast<std::size_t>(row) * width + col]; }
  // Fractional pixel-edge coordinates (col, row) of a WGS84 point; NaN when it does not
  // transform (outside the projection's domain).
  glm::dvec2 pixelOf(double lat_deg, double lon_deg) const;
  // WGS84 position of fractional pixel-edge coordinates; nullopt when it does not transform.
  std::optional<GeoPoint> geoOf(glm::dvec2 pixel) const;
};

// Opens, checks and reads one DEM file (dem_reader.cpp). nullptr after a warning, or silently
// when `area` is set and the raster does not reach it (`outside_area` is then true).
std::unique_ptr<DemRaster> readDemRaster(const std::filesystem::path& file, const LocalFrame& frame,
                                         const std::optional<LocalBounds>& area, double margin_m,
                                         Diagnostics& diagnostics, bool& outside_area);

}  // namespace polis
