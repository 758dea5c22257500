#pragma once
// A city generated tile by tile while its OSM file is still being read (scene/tile_streamer).
// Tiles are squares of the local frame; a building belongs to the tile holding its outline's
// centroid. Tiles are first generated provisionally from what is known so far, then, once the
// file is read, compared with the final records and regenerated only where they changed, so
// the final city is the one buildCity makes from the whole file.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "city/city_builder.hpp"
#include "city/height_estimator.hpp"

namespace polis {

class Terrain;

inline constexpr double kDefaultTileSizeM = 250;
// A tile is handed to generation once it holds this many buildings: big enough that a piece
// is worth a draw, small enough that the first tiles come early in the way section.
inline constexpr std::size_t kDefaultTileFlushBuildings = 256;

// Tile of a record: floor(centroid / tile_size_m) of its outer rings' area centroid.
glm::ivec2 tileOf(const BuildingRecord& record, double tile_size_m);
// Piece key of a tile's batch: x and y in 24 bits each (tiles of ±8 M), batch in 16.
uint64_t tilePieceKey(glm::ivec2 tile, uint32_t batch);
// The tile and the batch a piece key names (tilePieceKey's inverse).
glm::ivec2 tileOfPieceKey(uint64_t key);
inline uint32_t batchOfPieceKey(uint64_t key) { return static_cast<uint32_t>(key & 0xFFFFu); }

struct TileBatch {
  glm::ivec2 tile{0};
  uint32_t batch = 0;                   // 0, 1, ... within the tile
  std::vector<BuildingRecord> records;  // file order
};

// Producer side: buckets records by tile and hands a tile over when it is full.
class TileBucketer {
 public:
  TileBucketer(double tile_size_m, std::size_t flush_buildings);
  // Appends the tiles that reached flush_buildings to `ready`.
  void add(std::span<const BuildingRecord> records, std::vector<TileBatch>& ready);
  // Every tile still holding records, in key order.
  void flushAll(std::vector<TileBatch>& ready);

 private:
  double m_tile_size_m;
  std::size_t m_flush_buildings;
  std::map<std::pair<int, int>, TileBatch> m_open;
  std::map<std::pair<int, int>, uint32_t> m_next_batch;
};

// Which tiles are made (a bake's shard makes its own). The others' records are processed as if
// made (heights, roofs, bases, fix-up checks), only not meshed: a made tile is the same bytes
// whatever the filter.
struct TileFilter {
  std::function<bool(glm::ivec2 tile)> make_tile;  // empty: every tile
  // Buildings of the other tiles meshed anyway, into takeMesh's city mesh only, never handed
  // over as pieces (the shop lights need every shop's walls).
  std::function<bool(const BuildingRecord&)> also_build;
};

struct TiledCityOptions {
  double tile_size_m = kDefaultTileSizeM;
  bool infer_roofs = true;
  std::string source;  // file name in warnings
  TileFilter filter;
};

struct SkippedTiles {  // the tiles a filter left unmade, as if made
  std::vector<glm::ivec2> with_geometry;  // would have held a non-empty piece, key order
  bool any_bounds = false;
  glm::vec3 bounds_min{0}, bounds_max{0};  // of those pieces' meshes, exact
  std::size_t buildings_probed = 0;        // meshed to find them (city/building_bounds.hpp)
};

struct TileFixUpStats {
  std::size_t tiles = 0;        // made tiles with buildings at the end
  std::size_t regenerated = 0;  // tiles whose records or bases changed after the parse
  std::size_t removed = 0;      // tiles left without buildings (their outlines were dropped)
  std::size_t pieces_removed = 0;
  std::size_t skipped = 0;  // tiles outside the filter (neither made nor regenerated)
  std::size_t buildings_meshed = 0;  // by the mesh builder, provisional and fix-ups together
};

// Consumer side; one thread.
class TiledCity {
 public:
  using PieceSink = std::function<void(uint64_t key, const CityMesh& mesh)>;
  using PieceRemover = std::function<void(uint64_t key)>;

  explicit TiledCity(TiledCityOptions options);

  // Tagged heights of records read so far (flushed or not), for provisional estimates.
  void learnHeights(std::span<const HeightSample> samples, std::span<const double> heights_m);
  // Generates a batch with provisional heights (tags, else neighbours known so far, else the
  // type's default), roofs inferred within the batch and bases on `terrain` (may be null).
  // Returns the piece for tilePieceKey(batch.tile, batch.batch), valid until the next call;
  // for a tile the filter does not make, only the also_build buildings (not a piece).
  const CityMesh& generate(TileBatch batch, const Terrain* terrain);

  // The file is read: `records` are the final buildings with heights and roofs filled as
  // loadCity fills them, `bases` their bases on the final terrain. Regenerates the tiles
  // whose records or bases differ from the provisional ones (replacing their pieces through
  // `set`, removing surplus batches through `remove`); tiles that match keep their pieces.
  // Tiles the filter does not make never reach `set` or `remove`.
  TileFixUpStats finish(const std::vector<BuildingRecord>& records, std::span<const double> bases,
                        const PieceSink& set, const PieceRemover& remove);

  // The whole city as one mesh, tiles in key order, buildings in file order within a tile;
  // sums the tiles' stats and appends their warnings. Empties this object.
  CityMesh takeMesh(CityBuildStats& stats, Diagnostics& diagnostics);

  SkippedTiles skippedTiles() const;  // between finish and takeMesh

  bool makes(glm::ivec2 tile) const;
  std::size_t batchesGenerated() const { return m_batches_generated; }

 private:
  struct Batch {
    CityMesh mesh;
    CityBuildStats stats;
    std::vector<Diagnostic> warnings;
  };
  struct Tile {
    std::vector<BuildingRecord> records;  // as generated, all batches in order
    std::vector<double> bases;
    std::vector<Batch> batches;
  };
  Batch build(const std::vector<BuildingRecord>& records, std::span<const double> bases);
  // build() of a tile's records, or of its also_build ones when the filter leaves it unmade.
  Batch buildTile(glm::ivec2 tile, const std::vector<BuildingRecord>& records,
                  std::span<const double> bases);

  TiledCityOptions m_options;
  std::map<std::pair<int, int>, Tile> m_tiles;
  std::vector<HeightSample> m_known;
  std::vector<double> m_known_heights;
  std::unique_ptr<HeightEstimator> m_estimator;
  std::size_t m_estimator_size = 0;  // known samples when the estimator was built
  std::size_t m_batches_generated = 0;
  std::size_t m_buildings_meshed = 0;
};

}  // namespace polis
