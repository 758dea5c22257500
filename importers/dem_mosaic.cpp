// DemMosaic: several rasters sampled as one height field in the local frame.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "importers/dem_raster.hpp"
#include "importers/dem_reader.hpp"

namespace polis {
namespace {

// Pixels: a neighbour raster's cell centre counts as inside it up to this far past its edge
// centres, so that abutting tiles whose grids line up are found despite rounding.
constexpr double kCentreTolerancePx = 1e-6;

bool coversPixel(const DemRaster& raster, glm::dvec2 p) {
  return p.x >= 0 && p.x <= raster.width && p.y >= 0 && p.y <= raster.height;
}

// Bilinear between cell centres at cell-centre coordinates (u, v) = pixel - 0.5, clamped into
// the raster (so edge values continue level).
double interiorBilinear(const DemRaster& raster, double u, double v) {
  u = std::clamp(u, 0.0, raster.width - 1.0);
  v = std::clamp(v, 0.0, raster.height - 1.0);
  const int c0 = std::min(static_cast<int>(u), std::max(raster.width - 2, 0));
  const int r0 = std::min(static_cast<int>(v), std::max(raster.height - 2, 0));
  const int c1 = std::min(c0 + 1, raster.width - 1), r1 = std::min(r0 + 1, raster.height - 1);
  const double fu = u - c0, fv = v - r0;
  const double top = raster.at(c0, r0) + fu * (raster.at(c1, r0) - raster.at(c0, r0));
  const double bottom = raster.at(c0, r1) + fu * (raster.at(c1, r1) - raster.at(c0, r1));
  return top + fv * (bottom - top);
}

// The value for cell (col, row) of rasters[self], which may lie beyond its edge: the first
// other raster whose cell centres enclose that cell's centre, else the nearest edge cell.
double cellValue(const std::vector<std::unique_ptr<DemRaster>>& rasters, std::size_t self, int col,
                 int row) {
  const DemRaster& raster = *rasters[self];
  if (col >= 0 && col < raster.width && row >= 0 && row < raster.height) return raster.at(col, row);
  if (rasters.size() > 1) {
    if (const auto geo = raster.geoOf({col + 0.5, row + 0.5})) {
      for (std::size_t j = 0; j < rasters.size(); ++j) {
        if (j == self) continue;
        const DemRaster& other = *rasters[j];
        const glm::dvec2 q = other.pixelOf(geo->lat_deg, geo->lon_deg) - 0.5;
        if (q.x >= -kCentreTolerancePx && q.x <= other.width - 1 + kCentreTolerancePx &&
            q.y >= -kCentreTolerancePx && q.y <= other.height - 1 + kCentreTolerancePx)
          return interiorBilinear(other, q.x, q.y);
      }
    }
  }
  return raster.at(std::clamp(col, 0, raster.width - 1), std::clamp(row, 0, raster.height - 1));
}

// Bilinear sample of rasters[self] at pixel-edge coordinates p inside its pixel extent; corners
// beyond its edge come from the neighbours (cellValue).
double sampleAt(const std::vector<std::unique_ptr<DemRaster>>& rasters, std::size_t self,
                glm::dvec2 p) {
  const DemRaster& raster = *rasters[self];
  const double u = p.x - 0.5, v = p.y - 0.5;
  const int c0 = static_cast<int>(std::floor(u)), r0 = static_cast<int>(std::floor(v));
  if (c0 >= 0 && c0 + 1 < raster.width && r0 >= 0 && r0 + 1 < raster.height)
    return interiorBilinear(raster, u, v);
  const double fu = u - c0, fv = v - r0;
  auto value = [&](int col, int row) { return cellValue(rasters, self, col, row); };
  const double v00 = value(c0, r0), v10 = value(c0 + 1, r0);
  const double v01 = value(c0, r0 + 1), v11 = value(c0 + 1, r0 + 1);
  const double top = v00 + fu * (v10 - v00), bottom = v01 + fu * (v11 - v01);
  return top + fv * (bottom - top);
}

}  // namespace

DemMosaic::DemMosaic(GeoPoint origin) : m_origin(origin), m_frame(origin) {}
DemMosaic::~DemMosaic() = default;
DemMosaic::DemMosaic(DemMosaic&&) noexcept = default;
DemMosaic& DemMosaic::operator=(DemMosaic&&) noexcept = default;

bool DemMosaic::add(const std::filesystem::path& file, Diagnostics& diagnostics,
                    const DemLoadOptions& options) {
  bool outside_area = false;
  auto raster =
      readDemRaster(file, m_frame, options.area, options.margin_m, diagnostics, outside_area);
  if (!raster) return false;
  m_rasters.push_back(std::move(raster));
  m_origin_elevation = absoluteAt(m_origin.lat_deg, m_origin.lon_deg);
  return true;
}

void DemMosaic::clear() {
  m_rasters.clear();
  m_origin_elevation = 0;
}

bool DemMosaic::empty() const { return m_rasters.empty(); }
std::size_t DemMosaic::rasterCount() const { return m_rasters.size(); }

std::optional<double> DemMosaic::elevationAt(double lat_deg, double lon_deg) const {
  for (std::size_t i = 0; i < m_rasters.size(); ++i) {
    const glm::dvec2 p = m_rasters[i]->pixelOf(lat_deg, lon_deg);
    if (coversPixel(*m_rasters[i], p)) return sampleAt(m_rasters, i, p);
  }
  return std::nullopt;
}

double DemMosaic::absoluteAt(double lat_deg, double lon_deg) const {
  if (m_rasters.empty()) return 0;
  std::size_t nearest = 0;
  glm::dvec2 nearest_pixel(0.5);
  double nearest_m = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < m_rasters.size(); ++i) {
    const DemRaster& raster = *m_rasters[i];
    const glm::dvec2 p = raster.pixelOf(lat_deg, lon_deg);
    if (coversPixel(raster, p)) return sampleAt(m_rasters, i, p);
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    // Beyond every raster: remember the nearest edge cell centre (pixels are nearly square in
    // metres at city scale, so pixel distance times cell size ranks rasters well enough).
    const glm::dvec2 edge(std::clamp(p.x, 0.5, raster.width - 0.5),
                          std::clamp(p.y, 0.5, raster.height - 0.5));
    const double distance_m = std::hypot(p.x - edge.x, p.y - edge.y) * raster.cell_size_m;
    if (distance_m < nearest_m) {
      nearest_m = distance_m;
      nearest = i;
      nearest_pixel = edge;
    }
  }
  return sampleAt(m_rasters, nearest, nearest_pixel);
}

double DemMosaic::heightAt(double x_m, double y_m) const {
  if (m_rasters.empty()) return 0;
  const GeoPoint geo = m_frame.toGeo({x_m, y_m, 0.0});
  return absoluteAt(geo.lat_deg, geo.lon_deg) - m_origin_elevation;
}

bool DemMosaic::covers(double x_m, double y_m) const {
  if (m_rasters.empty()) return false;
  const GeoPoint geo = m_frame.toGeo({x_m, y_m, 0.0});
  for (const auto& raster : m_rasters)
    if (coversPixel(*raster, raster->pixelOf(geo.lat_deg, geo.lon_deg))) return true;
  return false;
}

double DemMosaic::coverage(const LocalBounds& area, int samples_per_side) const {
  samples_per_side = std::max(samples_per_side, 1);
  std::size_t covered = 0, total = 0;
  for (int j = 0; j <= samples_per_side; ++j) {
    for (int i = 0; i <= samples_per_side; ++i) {
      const double x = area.min.x + area.width() * i / samples_per_side;
      const double y = area.min.y + area.height() * j / samples_per_side;
      covered += covers(x, y);
      ++total;
    }
  }
  return static_cast<double>(covered) / total;
}

double DemMosaic::cellSizeM() const {
  double finest = 0;
  for (const auto& raster : m_rasters)
    if (finest == 0 || raster->cell_size_m < finest) finest = raster->cell_size_m;
  return finest;
}

DemMosaic loadDemMosaic(const std::vector<std::filesystem::path>& files, const GeoPoint& origin,
                        Diagnostics& diagnostics, const DemLoadOptions& options) {
  DemMosaic mosaic(origin);
  for (const auto& file : files) mosaic.add(file, diagnostics, options);
  if (files.empty() || !options.area) return mosaic;
  if (mosaic.empty() || mosaic.coverage(*options.area) == 0) {
    mosaic.clear();
    std::string where;
    for (const auto& file : files) where += (where.empty() ? "" : ", ") + file.filename().string();
    char area[128];
    std::snprintf(area, sizeof area, "x %.0f .. %.0f m, y %.0f .. %.0f m", options.area->min.x,
                  options.area->max.x, options.area->min.y, options.area->max.y);
    diagnostics.warn("dem-no-coverage", where,
                     "none of the " + std::to_string(files.size()) +
                         " DEM files covers the scene area (" + area + "); using flat ground");
  }
  return mosaic;
}

}  // namespace polis
