#pragma once
// The ground: a height field (a DEM mosaic, or flat) over a scene extent, meshed as a regular
// grid cut into square chunks for culling and streaming, and queried by the city builder so
// that buildings stand on the drawn surface.
//
// Frame: local ENU metres (x east, y north, z up), heights relative to the scene origin's
// ground (see importers/dem_reader.hpp). The grid has lines at multiples of the spacing, which
// divides the chunk size, so chunk borders are grid lines, chunks align with multiples of the
// chunk size whatever the extent, and neighbouring chunks share their border vertices exactly.
// Lines at the extent's edges clip the outermost cells. Each cell is split along its
// south-west to north-east diagonal; surfaceHeightAt() and minHeightUnder() evaluate exactly
// that triangulated surface, not the smoother bilinear DEM, because the mesh is what is drawn.
#include <cstdint>
#include <functional>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "city/city_mesh.hpp"
#include "importers/building_record.hpp"
#include "importers/dem_reader.hpp"
#include "importers/diagnostics.hpp"
#include "importers/local_bounds.hpp"

namespace polis {

struct TerrainOptions {
  double chunk_size_m = 256;  // square chunks: small enough to cull, big enough to batch
  // Mesh spacing; 0: the height field's cell size divided by `subdivision` (SRTM3 near 44°N:
  // 67 m, so 64 m after fitting the chunk size). The spacing actually used is the largest
  // value not above this that divides chunk_size_m, see Terrain::spacingM().
  double spacing_m = 0;
  int subdivision = 1;         // > 1 refines the DEM's cells (bilinear in between)
  double flat_spacing_m = 64;  // flat ground needs no detail, only vertices for lighting
};

struct TerrainChunk {
  glm::ivec2 tile{0};  // covers [tile * chunk_size_m, (tile + 1) * chunk_size_m), clipped
  std::vector<CityVertex> vertices;  // building = kTerrainBuilding, facade_uv = (-1, -1)
  std::vector<uint32_t> indices;     // triangle list, counter-clockwise seen from above
  glm::vec3 bounds_min{0};
  glm::vec3 bounds_max{0};
};

// CityVertex::building of terrain vertices: no building.
inline constexpr uint32_t kTerrainBuilding = 0xFFFFFFFFu;

class Terrain {
 public:
  using HeightFunction = std::function<double(double x_m, double y_m)>;

  // Ground from a DEM mosaic, which must outlive this Terrain. An empty mosaic gives flat
  // ground silently (the loader already reported why); a mosaic that covers none of `extent`
  // gives flat ground and one "terrain-flat" notice. Throws std::invalid_argument when
  // `extent` is empty or the options are not positive.
  Terrain(const DemMosaic& dem, const LocalBounds& extent, Diagnostics& diagnostics,
          const TerrainOptions& options = {});
  // Ground from any height field with its natural cell size in metres (synthetic terrain,
  // tests). `height` must be thread-compatible and deterministic.
  Terrain(HeightFunction height, double cell_size_m, const LocalBounds& extent,
          const TerrainOptions& options = {});
  static Terrain flat(const LocalBounds& extent, const TerrainOptions& options = {});

  bool isFlat() const { return m_flat; }
  const LocalBounds& extent() const { return m_extent; }
  double spacingM() const { return m_spacing; }
  double chunkSizeM() const { return m_options.chunk_size_m; }

  // The height field itself (bilinear DEM), metres relative to the origin.
  double heightAt(double x_m, double y_m) const;
  // Height of the triangulated mesh as drawn; points beyond the extent take its nearest edge.
  double surfaceHeightAt(double x_m, double y_m) const;
  // Lowest height of the drawn surface under `footprint` (outer ring; holes do not matter for
  // a building's base): exact, from the footprint's vertices, its crossings of grid lines and
  // cell diagonals, and the grid vertices inside it. Use it as a building's base so walls
  // reach the ground on slopes. Parts beyond the extent see the edge heights continued
  // (there the result is approximate).
  double minHeightUnder(const Polygon& footprint) const;

  // All chunks overlapping the extent, row by row from the south-west. Normals come from the
  // height field by central differences over one spacing (also at the extent's edge); colour
  // goes from grass on gentle slopes to bare soil on steep ones.
  std::vector<TerrainChunk> buildChunks() const;

 private:
  Terrain(HeightFunction height, double spacing_m, const LocalBounds& extent,
          const TerrainOptions& options, bool flat);
  void sampleGrid();
  // Height at grid vertex (i, j); -1 and size() reach the border beyond the extent.
  float node(int i, int j) const {
    return m_heights[static_cast<std::size_t>(j + 1) * m_stride + static_cast<std::size_t>(i + 1)];
  }
  // Cell of the clipped grid containing a point (already clamped into the extent).
  glm::ivec2 cellOf(glm::dvec2 p) const;
  double cellSurface(glm::ivec2 cell, glm::dvec2 p) const;

  HeightFunction m_height;
  LocalBounds m_extent;
  TerrainOptions m_options;
  bool m_flat = false;
  double m_spacing = 0;
  std::vector<double> m_xs, m_ys;  // grid lines inside the extent, edges included, ascending
  // Heights at the grid vertices plus a one-spacing border beyond the extent for the normals:
  // (m_xs.size() + 2) × (m_ys.size() + 2), row-major from the south-west.
  std::vector<float> m_heights;
  std::size_t m_stride = 0;
};

}  // namespace polis
