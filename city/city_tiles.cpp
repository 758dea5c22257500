#include "city/city_tiles.hpp"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <limits>

#include "city/building_bounds.hpp"
#include "city/roof_inference.hpp"

namespace polis {
namespace {

// The estimator is rebuilt (a sort of every known sample) only when the known set grew by this
// factor: provisional heights need not be exact, the fix-up corrects them.
constexpr double kEstimatorRegrowth = 1.25;

std::pair<int, int> cellKey(glm::ivec2 tile) { return {tile.x, tile.y}; }

void appendBatch(CityMesh& out, CityMesh&& piece, glm::vec3& lo, glm::vec3& hi) {
  const auto vertex_base = static_cast<uint32_t>(out.vertices.size());
  const auto index_base = static_cast<uint32_t>(out.indices.size());
  const auto building_base = static_cast<uint32_t>(out.buildings.size());
  for (CityVertex v : piece.vertices) {
    v.building += building_base;
    out.vertices.push_back(v);
  }
  for (uint32_t i : piece.indices) out.indices.push_back(i + vertex_base);
  for (BuildingDraw d : piece.buildings) {
    d.first_index += index_base;
    lo = glm::min(lo, d.bounds_min);
    hi = glm::max(hi, d.bounds_max);
    out.buildings.push_back(d);
  }
  for (FacadeFrame f : piece.facades) {
    f.building += building_base;
    out.facades.push_back(f);
  }
  piece = {};
}

void addStats(CityBuildStats& sum, const CityBuildStats& s) {
  sum.buildings += s.buildings;
  sum.skipped += s.skipped;
  for (int k = 0; k < kRoofShapeCount; ++k) sum.roofs_by_shape[k] += s.roofs_by_shape[k];
  sum.unknown_roof_shapes += s.unknown_roof_shapes;
  sum.roof_fallbacks += s.roof_fallbacks;
}

}  // namespace

glm::ivec2 tileOf(const BuildingRecord& record, double tile_size_m) {
  // Shoelace centroid of all outer rings; a degenerate footprint falls back to its mean vertex.
  double area = 0;
  glm::dvec2 weighted(0), mean(0);
  std::size_t points = 0;
  for (const Polygon& polygon : record.polygons) {
    const Ring& r = polygon.outer;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const glm::dvec2 p = r[i], q = r[(i + 1) % r.size()];
      const double cross = p.x * q.y - q.x * p.y;
      area += cross;
      weighted += (p + q) * cross;
      mean += p;
      ++points;
    }
  }
  glm::dvec2 c = points ? mean / static_cast<double>(points) : glm::dvec2(0);
  if (std::abs(area) > 1e-9) c = weighted / (3.0 * area);
  if (!std::isfinite(c.x) || !std::isfinite(c.y)) c = glm::dvec2(0);
  return {static_cast<int>(std::floor(c.x / tile_size_m)),
          static_cast<int>(std::floor(c.y / tile_size_m))};
}

uint64_t tilePieceKey(glm::ivec2 tile, uint32_t batch) {
  const auto x = static_cast<uint64_t>(static_cast<uint32_t>(tile.x) & 0xFFFFFFu);
  const auto y = static_cast<uint64_t>(static_cast<uint32_t>(tile.y) & 0xFFFFFFu);
  return (x << 40) | (y << 16) | (batch & 0xFFFFu);
}

glm::ivec2 tileOfPieceKey(uint64_t key) {
  // The 24-bit fields, sign-extended.
  const auto field = [](uint64_t v) { return static_cast<int32_t>(static_cast<uint32_t>(v << 8)) >> 8; };
  return {field((key >> 40) & 0xFFFFFF), field((key >> 16) & 0xFFFFFF)};
}

TileBucketer::TileBucketer(double tile_size_m, std::size_t flush_buildings)
    : m_tile_size_m(tile_size_m), m_flush_buildings(std::max<std::size_t>(flush_buildings, 1)) {}

void TileBucketer::add(std::span<const BuildingRecord> records, std::vector<TileBatch>& ready) {
  for (const BuildingRecord& record : records) {
    const glm::ivec2 tile = tileOf(record, m_tile_size_m);
    TileBatch& open = m_open[cellKey(tile)];
    open.tile = tile;
    open.records.push_back(record);
    if (open.records.size() < m_flush_buildings) continue;
    uint32_t& next = m_next_batch[cellKey(tile)];
    open.batch = next++;
    ready.push_back(std::move(open));
    m_open.erase(cellKey(tile));
  }
}

void TileBucketer::flushAll(std::vector<TileBatch>& ready) {
  for (auto& [key, open] : m_open) {
    open.batch = m_next_batch[key]++;
    ready.push_back(std::move(open));
  }
  m_open.clear();
}

TiledCity::TiledCity(TiledCityOptions options) : m_options(std::move(options)) {}

void TiledCity::learnHeights(std::span<const HeightSample> samples,
                             std::span<const double> heights_m) {
  m_known.insert(m_known.end(), samples.begin(), samples.end());
  m_known_heights.insert(m_known_heights.end(), heights_m.begin(), heights_m.end());
}

bool TiledCity::makes(glm::ivec2 tile) const {
  return !m_options.filter.make_tile || m_options.filter.make_tile(tile);
}

TiledCity::Batch TiledCity::build(const std::vector<BuildingRecord>& records,
                                  std::span<const double> bases) {
  m_buildings_meshed += records.size();
  Batch batch;
  Diagnostics diagnostics;
  batch.mesh = buildCityOnBases(records, bases, m_options.source, diagnostics, &batch.stats);
  batch.warnings = diagnostics.all();
  return batch;
}

TiledCity::Batch TiledCity::buildTile(glm::ivec2 tile, const std::vector<BuildingRecord>& records,
                                      std::span<const double> bases) {
  if (makes(tile)) return build(records, bases);
  std::vector<BuildingRecord> also;
  std::vector<double> also_bases;
  if (m_options.filter.also_build)
    for (std::size_t i = 0; i < records.size(); ++i)
      if (m_options.filter.also_build(records[i])) {
        also.push_back(records[i]);
        also_bases.push_back(bases[i]);
      }
  return also.empty() ? Batch{} : build(also, also_bases);
}

const CityMesh& TiledCity::generate(TileBatch input, const Terrain* terrain) {
  std::vector<BuildingRecord>& records = input.records;
  const bool any_missing = std::any_of(records.begin(), records.end(), [](const auto& r) {
    return !taggedTotalHeight(r).has_value();
  });
  if (any_missing && (!m_estimator || m_known.size() >= kEstimatorRegrowth * m_estimator_size)) {
    m_estimator = std::make_unique<HeightEstimator>(m_known, m_known_heights);
    m_estimator_size = m_known.size();
  }
  for (BuildingRecord& r : records)
    if (!taggedTotalHeight(r)) r.height_m = estimatedHeight(*m_estimator, r);
  if (m_options.infer_roofs) inferMissingRoofShapes(records);
  const std::vector<double> bases = buildingBaseHeights(records, terrain);

  Tile& tile = m_tiles[cellKey(input.tile)];
  tile.batches.push_back(buildTile(input.tile, records, bases));
  tile.bases.insert(tile.bases.end(), bases.begin(), bases.end());
  for (BuildingRecord& r : records) tile.records.push_back(std::move(r));
  ++m_batches_generated;
  return tile.batches.back().mesh;
}

TileFixUpStats TiledCity::finish(const std::vector<BuildingRecord>& records,
                                 std::span<const double> bases, const PieceSink& set,
                                 const PieceRemover& remove) {
  std::map<std::pair<int, int>, std::vector<std::size_t>> final_tiles;
  for (std::size_t i = 0; i < records.size(); ++i)
    final_tiles[cellKey(tileOf(records[i], m_options.tile_size_m))].push_back(i);

  TileFixUpStats stats;
  // Tiles whose every building was dropped (outlines replaced by parts, duplicates).
  for (auto it = m_tiles.begin(); it != m_tiles.end();) {
    if (final_tiles.count(it->first)) {
      ++it;
      continue;
    }
    const glm::ivec2 tile(it->first.first, it->first.second);
    if (makes(tile)) {
      for (uint32_t b = 0; b < it->second.batches.size(); ++b) remove(tilePieceKey(tile, b));
      stats.pieces_removed += it->second.batches.size();
      ++stats.removed;
    }
    it = m_tiles.erase(it);
  }
  for (const auto& [key, indices] : final_tiles) {
    const glm::ivec2 coords(key.first, key.second);
    const bool made = makes(coords);
    ++(made ? stats.tiles : stats.skipped);
    Tile& tile = m_tiles[key];
    bool same = tile.records.size() == indices.size();
    for (std::size_t k = 0; same && k < indices.size(); ++k)
      same = tile.bases[k] == bases[indices[k]] && tile.records[k] == records[indices[k]];
    if (same) continue;
    if (made) {
      ++stats.regenerated;
      for (uint32_t b = 1; b < tile.batches.size(); ++b) remove(tilePieceKey(coords, b));
      stats.pieces_removed += tile.batches.empty() ? 0 : tile.batches.size() - 1;
    }
    tile.records.clear();
    tile.bases.clear();
    for (std::size_t i : indices) {
      tile.records.push_back(records[i]);
      tile.bases.push_back(bases[i]);
    }
    tile.batches.clear();
    tile.batches.push_back(buildTile(coords, tile.records, tile.bases));
    if (made) set(tilePieceKey(coords, 0), tile.batches.back().mesh);
  }
  stats.buildings_meshed = m_buildings_meshed;
  return stats;
}

SkippedTiles TiledCity::skippedTiles() const {
  SkippedTiles out;
  std::vector<const BuildingRecord*> records;
  std::vector<double> bases;
  std::vector<std::pair<glm::ivec2, std::size_t>> tiles;  // tile, its first record
  for (const auto& [key, tile] : m_tiles) {
    const glm::ivec2 coords(key.first, key.second);
    if (makes(coords) || tile.records.empty()) continue;
    tiles.emplace_back(coords, records.size());
    for (std::size_t i = 0; i < tile.records.size(); ++i) {
      records.push_back(&tile.records[i]);
      bases.push_back(tile.bases[i]);
    }
  }
  BuildingBoundsProbe probe(records, bases);
  for (std::size_t t = 0; t < tiles.size(); ++t) {
    const std::size_t end = t + 1 < tiles.size() ? tiles[t + 1].second : records.size();
    // Usually the tile's first building already has geometry.
    for (std::size_t i = tiles[t].second; i < end; ++i)
      if (probe.hasGeometry(i)) {
        out.with_geometry.push_back(tiles[t].first);
        break;
      }
  }
  if (const auto bounds = probe.bounds()) {
    out.any_bounds = true;
    out.bounds_min = bounds->min;
    out.bounds_max = bounds->max;
  }
  out.buildings_probed = probe.meshed();
  return out;
}

CityMesh TiledCity::takeMesh(CityBuildStats& stats, Diagnostics& diagnostics) {
  CityMesh mesh;
  std::size_t vertices = 0, indices = 0, buildings = 0, facades = 0;
  for (const auto& [key, tile] : m_tiles)
    for (const Batch& b : tile.batches) {
      vertices += b.mesh.vertices.size();
      indices += b.mesh.indices.size();
      buildings += b.mesh.buildings.size();
      facades += b.mesh.facades.size();
    }
  mesh.vertices.reserve(vertices);
  mesh.indices.reserve(indices);
  mesh.buildings.reserve(buildings);
  mesh.facades.reserve(facades);
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (auto& [key, tile] : m_tiles)
    for (Batch& b : tile.batches) {
      appendBatch(mesh, std::move(b.mesh), lo, hi);
      addStats(stats, b.stats);
      for (const Diagnostic& d : b.warnings) diagnostics.warn(d.kind, d.where, d.message);
    }
  if (!mesh.buildings.empty()) {
    mesh.bounds_min = lo;
    mesh.bounds_max = hi;
  }
  m_tiles.clear();
  return mesh;
}

}  // namespace polis
