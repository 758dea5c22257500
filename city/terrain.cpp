#include "city/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <limits>
#include <stdexcept>
#include <string>

#include "importers/footprint_geometry.hpp"

namespace polis {
namespace {

// 16 M vertices (64 MB of heights) bound the grid; beyond that the spacing is coarsened, which
// only very large extents at very fine spacings reach.
constexpr double kMaxNodes = 16.0 * 1024 * 1024;
// Fraction of the spacing within which a grid line merges into an extent edge, so no sliver
// cells appear where the extent almost meets a grid line.
constexpr double kMergeFraction = 1e-3;
// Linear RGB albedos: meadow grass on gentle slopes, bare soil and scree on steep ones.
constexpr glm::vec3 kGrass{0.085f, 0.14f, 0.035f};
constexpr glm::vec3 kSoil{0.19f, 0.14f, 0.09f};
// 1 - cos(slope) where grass starts to give way (~25°) and where it is gone (~40°).
constexpr float kGrassUntil = 0.094f;
constexpr float kSoilFrom = 0.234f;

void checkArguments(const LocalBounds& extent, const TerrainOptions& options) {
  if (!extent.valid()) {
    char message[160];
    std::snprintf(message, sizeof message, "terrain extent is empty: x %g .. %g, y %g .. %g",
                  extent.min.x, extent.max.x, extent.min.y, extent.max.y);
    throw std::invalid_argument(message);
  }
  if (!(options.chunk_size_m > 0) || !(options.flat_spacing_m > 0) || options.subdivision < 1 ||
      !(options.spacing_m >= 0))
    throw std::invalid_argument(
        "terrain options: chunk_size_m and flat_spacing_m must be > 0, spacing_m >= 0, "
        "subdivision >= 1");
}

// Grid lines at multiples of `spacing` strictly inside [lo, hi], plus lo and hi themselves.
std::vector<double> gridLines(double lo, double hi, double spacing) {
  const double merge = kMergeFraction * spacing;
  std::vector<double> lines{lo};
  for (double k = std::floor(lo / spacing) + 1;; ++k) {
    const double x = k * spacing;
    if (x >= hi - merge) break;
    if (x > lo + merge) lines.push_back(x);
  }
  lines.push_back(hi);
  return lines;
}

// Index of the cell [lines[i], lines[i + 1]] containing v (clamped to the first/last cell).
int cellIndex(const std::vector<double>& lines, double v) {
  const auto it = std::upper_bound(lines.begin(), lines.end(), v);
  const int i = static_cast<int>(it - lines.begin()) - 1;
  return std::clamp(i, 0, static_cast<int>(lines.size()) - 2);
}

// Indices [first, last] of the lines within [lo - tolerance, hi + tolerance].
std::pair<int, int> linesWithin(const std::vector<double>& lines, double lo, double hi,
                                double tolerance) {
  const auto first = std::lower_bound(lines.begin(), lines.end(), lo - tolerance);
  const auto last = std::upper_bound(lines.begin(), lines.end(), hi + tolerance);
  return {static_cast<int>(first - lines.begin()), static_cast<int>(last - lines.begin()) - 1};
}

glm::vec3 groundColour(const glm::vec3& normal) {
  const float steep = 1.0f - normal.z;
  const float t = std::clamp((steep - kGrassUntil) / (kSoilFrom - kGrassUntil), 0.0f, 1.0f);
  const float smooth = t * t * (3.0f - 2.0f * t);
  return kGrass + smooth * (kSoil - kGrass);
}

Terrain fromDem(const DemMosaic& dem, const LocalBounds& extent, Diagnostics& diagnostics,
                const TerrainOptions& options) {
  checkArguments(extent, options);
  if (dem.empty()) return Terrain::flat(extent, options);
  if (dem.coverage(extent) == 0) {
    char message[200];
    std::snprintf(message, sizeof message,
                  "the %zu loaded DEM rasters cover none of the terrain extent (x %.0f .. %.0f "
                  "m, y %.0f .. %.0f m); using flat ground",
                  dem.rasterCount(), extent.min.x, extent.max.x, extent.min.y, extent.max.y);
    diagnostics.warn("terrain-flat", "terrain", message);
    return Terrain::flat(extent, options);
  }
  return Terrain([&dem](double x, double y) { return dem.heightAt(x, y); }, dem.cellSizeM(), extent,
                 options);
}

}  // namespace

Terrain::Terrain(const DemMosaic& dem, const LocalBounds& extent, Diagnostics& diagnostics,
                 const TerrainOptions& options)
    : Terrain(fromDem(dem, extent, diagnostics, options)) {}

Terrain::Terrain(HeightFunction height, double cell_size_m, const LocalBounds& extent,
                 const TerrainOptions& options)
    : Terrain(std::move(height), cell_size_m, extent, options, false) {}

Terrain Terrain::flat(const LocalBounds& extent, const TerrainOptions& options) {
  return Terrain(nullptr, 0, extent, options, true);
}

Terrain::Terrain(HeightFunction height, double cell_size_m, const LocalBounds& extent,
                 const TerrainOptions& options, bool flat)
    : m_height(std::move(height)), m_extent(extent), m_options(options), m_flat(flat) {
  checkArguments(extent, options);
  if (!flat && (!m_height || !(cell_size_m > 0)))
    throw std::invalid_argument("terrain: a height function with a positive cell size is needed");
  const double chunk = options.chunk_size_m;
  const double wanted = options.spacing_m > 0 ? options.spacing_m
                        : flat                ? options.flat_spacing_m
                                              : cell_size_m / options.subdivision;
  // A whole number of cells per chunk puts chunk borders on grid lines.
  double per_chunk = std::max(1.0, std::ceil(chunk / wanted - 1e-9));
  auto nodes = [&](double spacing) {
    return (extent.width() / spacing + 3) * (extent.height() / spacing + 3);
  };
  while (per_chunk > 1 && nodes(chunk / per_chunk) > kMaxNodes)
    per_chunk = std::ceil(per_chunk / 2);
  m_spacing = chunk / per_chunk;
  m_xs = gridLines(extent.min.x, extent.max.x, m_spacing);
  m_ys = gridLines(extent.min.y, extent.max.y, m_spacing);
  sampleGrid();
}

void Terrain::sampleGrid() {
  m_stride = m_xs.size() + 2;
  m_heights.assign(m_stride * (m_ys.size() + 2), 0.0f);
  if (m_flat) return;
  const int nx = static_cast<int>(m_xs.size()), ny = static_cast<int>(m_ys.size());
  for (int j = -1; j <= ny; ++j) {
    const double y = j < 0 ? m_ys.front() - m_spacing : j == ny ? m_ys.back() + m_spacing : m_ys[j];
    for (int i = -1; i <= nx; ++i) {
      const double x = i < 0     ? m_xs.front() - m_spacing
                       : i == nx ? m_xs.back() + m_spacing
                                 : m_xs[i];
      m_heights[(j + 1) * m_stride + i + 1] = static_cast<float>(m_height(x, y));
    }
  }
}

double Terrain::heightAt(double x_m, double y_m) const { return m_flat ? 0.0 : m_height(x_m, y_m); }

glm::ivec2 Terrain::cellOf(glm::dvec2 p) const {
  return {cellIndex(m_xs, p.x), cellIndex(m_ys, p.y)};
}

double Terrain::cellSurface(glm::ivec2 cell, glm::dvec2 p) const {
  const int i = cell.x, j = cell.y;
  const double fu = std::clamp((p.x - m_xs[i]) / (m_xs[i + 1] - m_xs[i]), 0.0, 1.0);
  const double fv = std::clamp((p.y - m_ys[j]) / (m_ys[j + 1] - m_ys[j]), 0.0, 1.0);
  const double h00 = node(i, j), h10 = node(i + 1, j);
  const double h01 = node(i, j + 1), h11 = node(i + 1, j + 1);
  // The two triangles of the cell, split along its south-west to north-east diagonal.
  if (fu >= fv) return h00 + fu * (h10 - h00) + fv * (h11 - h10);
  return h00 + fv * (h01 - h00) + fu * (h11 - h01);
}

double Terrain::surfaceHeightAt(double x_m, double y_m) const {
  if (m_flat) return 0.0;
  const glm::dvec2 p = m_extent.clamp({x_m, y_m});
  return cellSurface(cellOf(p), p);
}

double Terrain::minHeightUnder(const Polygon& footprint) const {
  const Ring& ring = footprint.outer;
  if (m_flat || ring.empty()) return 0.0;
  double lowest = std::numeric_limits<double>::max();
  auto visit = [&](glm::dvec2 p) { lowest = std::min(lowest, surfaceHeightAt(p.x, p.y)); };

  // The surface is linear on each triangle, so along an edge its minimum is at an end, a grid
  // line crossing or a diagonal crossing; inside, at a grid vertex.
  std::vector<double> ts;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const glm::dvec2 a = ring[k], b = ring[(k + 1) % ring.size()];
    ts.assign({0.0, 1.0});
    auto crossings = [&ts](const std::vector<double>& lines, double from, double to) {
      if (from == to) return;
      const auto lo = std::upper_bound(lines.begin(), lines.end(), std::min(from, to));
      const auto hi = std::lower_bound(lines.begin(), lines.end(), std::max(from, to));
      for (auto it = lo; it < hi; ++it) ts.push_back((*it - from) / (to - from));
    };
    crossings(m_xs, a.x, b.x);
    crossings(m_ys, a.y, b.y);
    std::sort(ts.begin(), ts.end());
    for (std::size_t t = 0; t + 1 < ts.size(); ++t) {
      // Between two crossings the clamped edge runs straight through one cell.
      const glm::dvec2 p0 = m_extent.clamp(a + ts[t] * (b - a));
      const glm::dvec2 p1 = m_extent.clamp(a + ts[t + 1] * (b - a));
      visit(p0);
      const glm::ivec2 cell = cellOf(0.5 * (p0 + p1));
      auto diagonal = [&](glm::dvec2 p) {
        return (p.x - m_xs[cell.x]) / (m_xs[cell.x + 1] - m_xs[cell.x]) -
               (p.y - m_ys[cell.y]) / (m_ys[cell.y + 1] - m_ys[cell.y]);
      };
      const double g0 = diagonal(p0), g1 = diagonal(p1);
      if ((g0 < 0 && g1 > 0) || (g0 > 0 && g1 < 0)) {
        const glm::dvec2 p = p0 + (g0 / (g0 - g1)) * (p1 - p0);
        lowest = std::min(lowest, cellSurface(cell, p));
      }
    }
    visit(m_extent.clamp(b));
  }

  glm::dvec2 lo = ring.front(), hi = ring.front();
  for (const glm::dvec2& p : ring) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const auto [i0, i1] = linesWithin(m_xs, lo.x, hi.x, 0.0);
  const auto [j0, j1] = linesWithin(m_ys, lo.y, hi.y, 0.0);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      if (pointInRing(ring, {m_xs[i], m_ys[j]})) lowest = std::min<double>(lowest, node(i, j));
  return lowest;
}

std::vector<TerrainChunk> Terrain::buildChunks() const {
  const double chunk = m_options.chunk_size_m;
  const double tolerance = kMergeFraction * m_spacing;
  const int nx = static_cast<int>(m_xs.size()), ny = static_cast<int>(m_ys.size());
  auto xAt = [&](int i) {
    return i < 0 ? m_xs.front() - m_spacing : i >= nx ? m_xs.back() + m_spacing : m_xs[i];
  };
  auto yAt = [&](int j) {
    return j < 0 ? m_ys.front() - m_spacing : j >= ny ? m_ys.back() + m_spacing : m_ys[j];
  };
  const int tx0 = static_cast<int>(std::floor((m_extent.min.x + tolerance) / chunk));
  const int tx1 = static_cast<int>(std::floor((m_extent.max.x - tolerance) / chunk));
  const int ty0 = static_cast<int>(std::floor((m_extent.min.y + tolerance) / chunk));
  const int ty1 = static_cast<int>(std::floor((m_extent.max.y - tolerance) / chunk));

  std::vector<TerrainChunk> chunks;
  for (int ty = ty0; ty <= ty1; ++ty) {
    const auto [j0, j1] = linesWithin(m_ys, ty * chunk, (ty + 1) * chunk, tolerance);
    if (j1 <= j0) continue;
    for (int tx = tx0; tx <= tx1; ++tx) {
      const auto [i0, i1] = linesWithin(m_xs, tx * chunk, (tx + 1) * chunk, tolerance);
      if (i1 <= i0) continue;
      TerrainChunk out;
      out.tile = {tx, ty};
      const int columns = i1 - i0 + 1;
      out.vertices.reserve(static_cast<std::size_t>(columns) * (j1 - j0 + 1));
      out.bounds_min = glm::vec3(std::numeric_limits<float>::max());
      out.bounds_max = glm::vec3(std::numeric_limits<float>::lowest());
      for (int j = j0; j <= j1; ++j) {
        for (int i = i0; i <= i1; ++i) {
          // Central differences on the sampled grid, one spacing beyond the extent at its edge.
          const double dzdx = (node(i + 1, j) - node(i - 1, j)) / (xAt(i + 1) - xAt(i - 1));
          const double dzdy = (node(i, j + 1) - node(i, j - 1)) / (yAt(j + 1) - yAt(j - 1));
          CityVertex v;
          v.position =
              glm::vec3(static_cast<float>(m_xs[i]), static_cast<float>(m_ys[j]), node(i, j));
          v.normal = glm::vec3(glm::normalize(glm::dvec3(-dzdx, -dzdy, 1.0)));
          v.colour = groundColour(v.normal);
          v.facade_uv = glm::vec2(-1.0f);
          v.building = kTerrainBuilding;
          out.bounds_min = glm::min(out.bounds_min, v.position);
          out.bounds_max = glm::max(out.bounds_max, v.position);
          out.vertices.push_back(v);
        }
      }
      out.indices.reserve(static_cast<std::size_t>(i1 - i0) * (j1 - j0) * 6);
      for (int j = 0; j < j1 - j0; ++j) {
        for (int i = 0; i < i1 - i0; ++i) {
          const uint32_t sw = static_cast<uint32_t>(j * columns + i), se = sw + 1;
          const uint32_t nw = sw + static_cast<uint32_t>(columns), ne = nw + 1;
          out.indices.insert(out.indices.end(), {sw, se, ne, sw, ne, nw});
        }
      }
      chunks.push_back(std::move(out));
    }
  }
  return chunks;
}

}  // namespace polis
