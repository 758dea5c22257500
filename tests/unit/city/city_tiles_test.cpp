// Tiles: bucketing by centroid, provisional generation and the fix-up that regenerates only
// the tiles whose records changed, ending with the city buildCity makes from the final records.
#include <gtest/gtest.h>

#include <map>

#include "city/city_tiles.hpp"

namespace polis {
namespace {

BuildingRecord square(int64_t id, double x, double y, std::optional<double> height) {
  BuildingRecord r;
  r.osm_id = id;
  r.building_type = "yes";
  r.roof_shape = "flat";
  r.height_m = height;
  r.polygons.push_back({{{x - 4, y - 4}, {x + 4, y - 4}, {x + 4, y + 4}, {x - 4, y + 4}}, {}});
  return r;
}

// 2 x 2 tiles of 100 m, 9 buildings each; tile (1, 1) leaves its heights to the estimate.
std::vector<BuildingRecord> town() {
  std::vector<BuildingRecord> records;
  int64_t id = 1;
  for (int ty = 0; ty < 2; ++ty)
    for (int tx = 0; tx < 2; ++tx)
      for (int k = 0; k < 9; ++k) {
        const double x = tx * 100 + 20 + (k % 3) * 25, y = ty * 100 + 20 + (k / 3) * 25;
        const bool tagged = !(tx == 1 && ty == 1);
        records.push_back(square(id++, x, y, tagged ? std::optional(6.0 + k) : std::nullopt));
      }
  return records;
}

TEST(CityTiles, TileOfUsesTheCentroidAndKeysAreDistinct) {
  EXPECT_EQ(tileOf(square(1, 10, 10, {}), 250), glm::ivec2(0, 0));
  EXPECT_EQ(tileOf(square(1, -10, 260, {}), 250), glm::ivec2(-1, 1));
  EXPECT_NE(tilePieceKey({-1, 0}, 0), tilePieceKey({0, -1}, 0));
  EXPECT_NE(tilePieceKey({3, 4}, 0), tilePieceKey({3, 4}, 1));
}

TEST(CityTiles, BucketerHandsOverFullTilesThenTheRest) {
  const std::vector<BuildingRecord> records = town();
  TileBucketer bucketer(100, 4);
  std::vector<TileBatch> ready;
  bucketer.add(records, ready);
  EXPECT_EQ(ready.size(), 8u);  // two full batches of 4 per tile
  for (const TileBatch& b : ready) EXPECT_EQ(b.records.size(), 4u);
  bucketer.flushAll(ready);
  ASSERT_EQ(ready.size(), 12u);  // the ninth building of each tile
  EXPECT_EQ(ready.back().batch, 2u);
  EXPECT_EQ(ready.back().records.size(), 1u);
}

TEST(CityTiles, FixUpRegeneratesOnlyChangedTilesAndMatchesBuildCity) {
  std::vector<BuildingRecord> records = town();
  TiledCity tiled({100, false, "town"});
  TileBucketer bucketer(100, 4);
  std::map<uint64_t, std::size_t> pieces;  // key -> index count
  std::vector<TileBatch> ready;
  bucketer.add(records, ready);
  bucketer.flushAll(ready);
  // Provisional: nothing known yet, so the untagged tile gets type defaults.
  for (TileBatch& b : ready) {
    const uint64_t key = tilePieceKey(b.tile, b.batch);
    pieces[key] = tiled.generate(std::move(b), nullptr).indices.size();
  }
  EXPECT_EQ(pieces.size(), 12u);

  // Final: neighbours known, and one tagged building dropped (an outline replaced by parts).
  records.erase(records.begin());
  estimateMissingHeights(records);
  const std::vector<double> bases(records.size(), 0.0);
  std::size_t set = 0, removed = 0;
  const TileFixUpStats stats = tiled.finish(
      records, bases,
      [&](uint64_t key, const CityMesh& mesh) {
        ++set;
        pieces[key] = mesh.indices.size();
      },
      [&](uint64_t key) {
        ++removed;
        pieces.erase(key);
      });
  EXPECT_EQ(stats.tiles, 4u);
  EXPECT_EQ(stats.regenerated, 2u);  // tile (0, 0) lost a building, (1, 1) got estimates
  EXPECT_EQ(set, 2u);
  EXPECT_EQ(removed, 4u);  // batches 1 and 2 of both regenerated tiles
  EXPECT_EQ(pieces.size(), 8u);

  Diagnostics diagnostics;
  CityBuildStats tile_stats;
  const CityMesh mesh = tiled.takeMesh(tile_stats, diagnostics);
  Diagnostics expected_diagnostics;
  const CityMesh expected = buildCity(records, "town", expected_diagnostics);
  ASSERT_EQ(mesh.buildings.size(), expected.buildings.size());
  EXPECT_EQ(mesh.indices.size(), expected.indices.size());
  EXPECT_EQ(mesh.facades.size(), expected.facades.size());
  EXPECT_EQ(tile_stats.buildings, records.size());
  EXPECT_EQ(mesh.bounds_min, expected.bounds_min);
  EXPECT_EQ(mesh.bounds_max, expected.bounds_max);
  // Same geometry per building, wherever its tile put it in the mesh.
  std::map<int64_t, std::vector<glm::vec3>> by_id;
  for (const BuildingDraw& d : expected.buildings)
    for (uint32_t i = 0; i < d.index_count; ++i)
      by_id[d.osm_id].push_back(expected.vertices[expected.indices[d.first_index + i]].position);
  for (const BuildingDraw& d : mesh.buildings) {
    std::vector<glm::vec3> positions;
    for (uint32_t i = 0; i < d.index_count; ++i)
      positions.push_back(mesh.vertices[mesh.indices[d.first_index + i]].position);
    EXPECT_EQ(positions, by_id[d.osm_id]) << "building " << d.osm_id;
  }
}

}  // namespace
}  // namespace polis
