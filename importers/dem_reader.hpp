#pragma once
// Digital elevation models (SRTM .hgt, GeoTIFF, ESRI ASCII grid .asc, anything GDAL reads as a
// georeferenced raster), mosaicked and sampled in the scene's local ENU frame.
//
// Heights. Polis uses heights relative to the scene origin: heightAt() is the DEM elevation at a
// point minus the elevation at the origin, so the ground at (0, 0) is z = 0 (OSM geometry has
// no heights of its own). Absolute elevations keep the file's vertical datum (SRTM: EGM96 geoid;
// a GeoTIFF: whatever it says) because only differences within a few kilometres matter. There
// is no Earth-curvature drop (0.7 m at 3 km), matching LocalFrame::toLocal2d for footprints.
//
// Sampling is bilinear between cell centres, in whatever CRS the raster uses (geographic or
// projected; GDAL's geotransform already encodes SRTM's and AAIGrid's cell-centre conventions).
// Several rasters form a mosaic: a point takes the first raster (in load order) whose cells
// cover it, and bilinear corners that fall off that raster's edge are taken from the next
// raster that has them, so abutting tiles join without seams. Beyond every raster the nearest
// raster's edge continues level, so terrain does not drop off a cliff at a DEM border.
//
// Voids (nodata, SRTM's -32768, NaN, values beyond the Earth's -12 km .. 9 km) are filled on
// load, see dem_void_fill.hpp. Bad files never abort: each becomes one Diagnostic naming the
// file and the problem, and that DEM is skipped.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "importers/diagnostics.hpp"
#include "importers/local_bounds.hpp"
#include "importers/local_frame.hpp"

namespace polis {

struct DemRaster;  // one loaded raster; private to importers/dem_*.cpp

struct DemLoadOptions {
  // When set, only the part of each raster covering `area` expanded by `margin_m` is read (a
  // 1°×1° SRTM1 tile is 50 MB as floats; a city needs a few percent of it), rasters that miss
  // it are skipped silently, and a mosaic that covers none of `area` becomes flat ground.
  std::optional<LocalBounds> area;
  double margin_m = 1000;  // beyond `area`: room for terrain normals and footprints at its edge
};

class DemMosaic {
 public:
  explicit DemMosaic(GeoPoint origin);
  ~DemMosaic();
  DemMosaic(DemMosaic&&) noexcept;
  DemMosaic& operator=(DemMosaic&&) noexcept;

  // Reads one DEM and appends it (earlier rasters win where they overlap). Returns false when
  // the file was skipped: a warning names it and says why ("dem-missing", "dem-corrupt",
  // "dem-unreadable", "dem-unsupported", "dem-empty"), or it lies outside options.area (silent).
  // A loaded file with voids adds one "dem-voids" remark. Recomputes the origin elevation.
  bool add(const std::filesystem::path& file, Diagnostics& diagnostics,
           const DemLoadOptions& options = {});
  // Drops every raster: heightAt() becomes 0 everywhere (flat ground).
  void clear();

  bool empty() const;
  std::size_t rasterCount() const;
  const GeoPoint& origin() const { return m_origin; }
  const LocalFrame& frame() const { return m_frame; }

  // Absolute elevation in metres (the file's datum); nullopt where no raster covers the point.
  std::optional<double> elevationAt(double lat_deg, double lon_deg) const;
  // Elevation at the scene origin, the reference for heightAt(); 0 for an empty mosaic. Taken
  // from the nearest raster edge when no raster covers the origin.
  double originElevation() const { return m_origin_elevation; }

  // Height in metres relative to the origin elevation at local (x east, y north) metres; the
  // nearest raster's edge value beyond every raster; 0 for an empty mosaic. Thread-safe.
  double heightAt(double x_m, double y_m) const;
  bool covers(double x_m, double y_m) const;
  // Fraction of a (samples_per_side + 1)² grid of points over `area` that some raster covers.
  double coverage(const LocalBounds& area, int samples_per_side = 16) const;
  // Finest cell size of the loaded rasters in metres (measured near each raster's centre);
  // 0 for an empty mosaic. The natural terrain mesh spacing.
  double cellSizeM() const;

 private:
  double absoluteAt(double lat_deg, double lon_deg) const;

  GeoPoint m_origin;
  LocalFrame m_frame;
  std::vector<std::unique_ptr<DemRaster>> m_rasters;
  double m_origin_elevation = 0;
};

// Loads `files` in order into one mosaic about `origin`. When options.area is set and the files
// (at least one given) cover none of it, the mosaic is cleared and one "dem-no-coverage" notice
// says the scene gets flat ground. An empty file list is a flat scene by choice: no notice.
DemMosaic loadDemMosaic(const std::vector<std::filesystem::path>& files, const GeoPoint& origin,
                        Diagnostics& diagnostics, const DemLoadOptions& options = {});

}  // namespace polis
