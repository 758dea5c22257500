// Opening and checking DEM files with GDAL, and the raster <-> WGS84 mapping. Sampling and the
// mosaic live in dem_mosaic.cpp.
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <GeographicLib/Geodesic.hpp>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <glm/common.hpp>
#include <limits>
#include <string>

#include "importers/dem_raster.hpp"
#include "importers/dem_void_fill.hpp"
#include "importers/gdal_support.hpp"

namespace polis {

namespace fs = std::filesystem;

void CoordinateTransformDeleter::operator()(OGRCoordinateTransformation* transform) const {
  OGRCoordinateTransformation::DestroyCT(transform);
}

glm::dvec2 DemRaster::pixelOf(double lat_deg, double lon_deg) const {
  double x = lon_deg, y = lat_deg;
  if (to_raster) {
    std::lock_guard lock(transform_mutex);
    int ok = 0;
    if (!to_raster->Transform(1, &x, &y, nullptr, &ok) || !ok) {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      return {nan, nan};
    }
  }
  return {(x - geotransform[0]) / geotransform[1], (y - geotransform[3]) / geotransform[5]};
}

std::optional<GeoPoint> DemRaster::geoOf(glm::dvec2 pixel) const {
  double x = geotransform[0] + pixel.x * geotransform[1];
  double y = geotransform[3] + pixel.y * geotransform[5];
  if (to_wgs84) {
    std::lock_guard lock(transform_mutex);
    int ok = 0;
    if (!to_wgs84->Transform(1, &x, &y, nullptr, &ok) || !ok) return std::nullopt;
  }
  return GeoPoint{y, x, 0.0};
}

namespace {

// A whole raster is read only up to this many cells (256 MB as floats); larger ones need an
// area so that only a window is read.
constexpr std::size_t kMaxCells = std::size_t{64} << 20;
// Elevations outside the Earth's range are voids in disguise (e.g. -3.4e38 float nodata).
constexpr double kLowestElevationM = -12000;
constexpr double kHighestElevationM = 9000;
// Perimeter samples per side when mapping a local area into a raster's pixel grid.
constexpr int kAreaSamplesPerSide = 16;

bool iequals(const std::string& a, const char* b) {
  const std::string lower_b(b);
  if (a.size() != lower_b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != lower_b[i]) return false;
  return true;
}

// SRTM tiles are raw big-endian int16 squares; GDAL recognises them by name and exact size, so
// anything else would only fail with "not recognised". Checking first gives a useful message.
std::optional<std::string> checkHgtSize(const fs::path& file) {
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (ec) return "cannot read its size: " + ec.message();
  for (uint64_t side : {1201u, 3601u})
    if (size == side * side * 2) return std::nullopt;
  if (size == 1801u * 3601u * 2) return std::nullopt;  // SRTM1 above 50°: half as many columns
  return std::to_string(size) +
         " bytes is not an SRTM tile (1201×1201 or 3601×3601 big-endian int16, " +
         std::to_string(1201u * 1201u * 2) + " or " + std::to_string(3601u * 3601u * 2) +
         " bytes): truncated or not SRTM";
}

double verticalUnitToMetres(const std::string& unit) {
  if (iequals(unit, "ft") || iequals(unit, "foot") || iequals(unit, "feet") ||
      iequals(unit, "international foot"))
    return 0.3048;
  if (iequals(unit, "us-ft") || iequals(unit, "us survey foot") || iequals(unit, "ftus"))
    return 1200.0 / 3937.0;
  return 1.0;
}

// Sets up WGS84 <-> raster CRS. Returns an error text, or "" on success.
std::string setUpTransforms(GDALDataset& dataset, DemRaster& raster, Diagnostics& diagnostics,
                            const std::string& where, const std::array<double, 6>& gt, int width,
                            int height) {
  OGRSpatialReference wgs84;
  wgs84.SetWellKnownGeogCS("WGS84");
  wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  const OGRSpatialReference* srs = dataset.GetSpatialRef();
  if (!srs || srs->IsEmpty()) {
    // Common for .asc files without a .prj: accept lon/lat-looking bounds as WGS84.
    const double x0 = gt[0], x1 = gt[0] + width * gt[1];
    const double y0 = gt[3], y1 = gt[3] + height * gt[5];
    const bool lon_lat = std::min(x0, x1) >= -180.5 && std::max(x0, x1) <= 360.5 &&
                         std::min(y0, y1) >= -90.5 && std::max(y0, y1) <= 90.5;
    if (!lon_lat) return "no coordinate reference system and the coordinates are not lon/lat";
    diagnostics.warn("dem-no-crs", where,
                     "no coordinate reference system; assuming WGS84 longitude/latitude");
    return "";
  }
  OGRSpatialReference raster_srs(*srs);
  raster_srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  if (raster_srs.IsGeographic() && raster_srs.IsSameGeogCS(&wgs84)) return "";
  raster.to_raster.reset(OGRCreateCoordinateTransformation(&wgs84, &raster_srs));
  raster.to_wgs84.reset(OGRCreateCoordinateTransformation(&raster_srs, &wgs84));
  if (!raster.to_raster || !raster.to_wgs84)
    return "no transformation between WGS84 and its coordinate reference system";
  // Points outside the projection's domain are normal while sampling a mosaic: they simply
  // miss this raster, and must not print GDAL errors.
  raster.to_raster->SetEmitErrors(false);
  raster.to_wgs84->SetEmitErrors(false);
  return "";
}

// Pixel window [col0, col1) × [row0, row1) of the raster that covers `area`; empty when the
// raster does not reach it.
struct Window {
  int col0 = 0, row0 = 0, col1 = 0, row1 = 0;
  bool empty() const { return col1 <= col0 || row1 <= row0; }
};

Window windowFor(const DemRaster& raster, const LocalFrame& frame, const LocalBounds& area) {
  glm::dvec2 lo(std::numeric_limits<double>::max()), hi(std::numeric_limits<double>::lowest());
  auto include = [&](double x, double y) {
    const GeoPoint geo = frame.toGeo({x, y, 0.0});
    const glm::dvec2 p = raster.pixelOf(geo.lat_deg, geo.lon_deg);
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  };
  for (int i = 0; i <= kAreaSamplesPerSide; ++i) {
    const double t = static_cast<double>(i) / kAreaSamplesPerSide;
    const double x = area.min.x + t * area.width(), y = area.min.y + t * area.height();
    include(x, area.min.y);
    include(x, area.max.y);
    include(area.min.x, y);
    include(area.max.x, y);
  }
  if (lo.x > hi.x) return {};
  // Two cells beyond, so bilinear sampling and central differences at the edge have data.
  auto lower = [](double v, int n) {
    return static_cast<int>(std::clamp(std::floor(v) - 2, 0.0, double(n)));
  };
  auto upper = [](double v, int n) {
    return static_cast<int>(std::clamp(std::ceil(v) + 2, 0.0, double(n)));
  };
  return {lower(lo.x, raster.width), lower(lo.y, raster.height), upper(hi.x, raster.width),
          upper(hi.y, raster.height)};
}

double cellSizeMetres(const DemRaster& raster) {
  const glm::dvec2 centre(raster.width / 2.0, raster.height / 2.0);
  const auto a = raster.geoOf(centre);
  const auto b = raster.geoOf(centre + glm::dvec2(1, 0));
  const auto c = raster.geoOf(centre + glm::dvec2(0, 1));
  if (!a || !b || !c) return 0;
  const auto& geodesic = GeographicLib::Geodesic::WGS84();
  double along_row = 0, along_col = 0;
  geodesic.Inverse(a->lat_deg, a->lon_deg, b->lat_deg, b->lon_deg, along_row);
  geodesic.Inverse(a->lat_deg, a->lon_deg, c->lat_deg, c->lon_deg, along_col);
  return std::min(along_row, along_col);
}

}  // namespace

std::unique_ptr<DemRaster> readDemRaster(const fs::path& file, const LocalFrame& frame,
                                         const std::optional<LocalBounds>& area, double margin_m,
                                         Diagnostics& diagnostics, bool& outside_area) {
  outside_area = false;
  const std::string where = file.string();
  auto skip = [&](const char* kind, const std::string& why) {
    diagnostics.warn(kind, where, why + "; DEM skipped");
    return nullptr;
  };
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return skip("dem-missing", "file not found");
  const bool is_hgt = iequals(file.extension().string(), ".hgt");
  if (is_hgt)
    if (auto problem = checkHgtSize(file)) return skip("dem-corrupt", *problem);

  registerGdalDrivers();
  GdalErrorCapture errors;
  GDALDatasetUniquePtr dataset(GDALDataset::Open(file.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  if (!dataset) {
    std::string why = "not a raster GDAL can read" + errors.reason();
    if (is_hgt) why += "; SRTM tiles must be named after their south-west corner, e.g. N43E007.hgt";
    return skip("dem-unreadable", why);
  }
  if (dataset->GetRasterCount() < 1) return skip("dem-unsupported", "no raster band");
  const int full_width = dataset->GetRasterXSize(), full_height = dataset->GetRasterYSize();
  if (full_width < 1 || full_height < 1) return skip("dem-unsupported", "raster has no cells");

  auto raster = std::make_unique<DemRaster>();
  raster->name = file.filename().string();
  if (dataset->GetGeoTransform(raster->geotransform.data()) != CE_None)
    return skip("dem-unsupported", "no georeferencing (geotransform)" + errors.reason());
  const auto& gt = raster->geotransform;
  if (gt[2] != 0 || gt[4] != 0) return skip("dem-unsupported", "rotated or sheared geotransform");
  if (gt[1] == 0 || gt[5] == 0 || !std::isfinite(gt[1]) || !std::isfinite(gt[5]))
    return skip("dem-unsupported", "degenerate geotransform (zero cell size)");
  if (auto problem = setUpTransforms(*dataset, *raster, diagnostics, where, raster->geotransform,
                                     full_width, full_height);
      !problem.empty())
    return skip("dem-unsupported", problem + errors.reason());

  raster->width = full_width;
  raster->height = full_height;
  Window window{0, 0, full_width, full_height};
  if (area) {
    window = windowFor(*raster, frame, area->expanded(margin_m));
    if (window.empty()) {
      outside_area = true;
      return nullptr;
    }
  }
  const int width = window.col1 - window.col0, height = window.row1 - window.row0;
  const std::size_t cells = static_cast<std::size_t>(width) * height;
  if (cells > kMaxCells)
    return skip("dem-unsupported", std::to_string(width) + "×" + std::to_string(height) +
                                       " cells are too many to read at once; give the scene "
                                       "area so that only the part it needs is read");

  GDALRasterBand* band = dataset->GetRasterBand(1);
  raster->values.resize(cells);
  if (band->RasterIO(GF_Read, window.col0, window.row0, width, height, raster->values.data(), width,
                     height, GDT_Float32, 0, 0, nullptr) != CE_None)
    return skip("dem-corrupt", "reading the elevations failed" + errors.reason());
  raster->width = width;
  raster->height = height;
  raster->geotransform[0] += window.col0 * gt[1];
  raster->geotransform[3] += window.row0 * gt[5];

  int has_nodata = 0;
  const double nodata = band->GetNoDataValue(&has_nodata);
  // SRTM marks voids with -32768 whether or not the file declares it.
  const bool int16 = band->GetRasterDataType() == GDT_Int16;
  int has_scale = 0, has_offset = 0;
  double scale = band->GetScale(&has_scale), offset = band->GetOffset(&has_offset);
  if (!has_scale || scale == 0) scale = 1;
  if (!has_offset) offset = 0;
  const double to_metres = verticalUnitToMetres(band->GetUnitType() ? band->GetUnitType() : "");

  std::vector<uint8_t> is_void(cells, 0);
  std::size_t voids = 0;
  for (std::size_t i = 0; i < cells; ++i) {
    const float raw = raster->values[i];
    const double metres = (raw * scale + offset) * to_metres;
    const bool bad = !std::isfinite(raw) || (has_nodata && raw == static_cast<float>(nodata)) ||
                     (int16 && raw == -32768.0f) || metres < kLowestElevationM ||
                     metres > kHighestElevationM;
    is_void[i] = bad;
    voids += bad;
    raster->values[i] = bad ? 0.0f : static_cast<float>(metres);
  }
  if (voids == cells) return skip("dem-empty", "every cell is a void (nodata)");
  if (voids > 0) {
    fillVoids(raster->values, width, height, is_void);
    char message[160];
    std::snprintf(message, sizeof message,
                  "%zu of %zu cells (%.2f %%) were voids, filled by "
                  "interpolation",
                  voids, cells, 100.0 * voids / cells);
    diagnostics.warn("dem-voids", where, message);
  }
  raster->cell_size_m = cellSizeMetres(*raster);
  if (!(raster->cell_size_m > 0)) return skip("dem-unsupported", "cannot measure its cell size");
  return raster;
}

}  // namespace polis
