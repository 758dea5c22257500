// The loads whose threads hand work to each other, on a real extract: the tiled load (the parse
// on a worker thread handing tiles to generation here, libosmium's PBF decoding pool, the
// ground, tree and furniture stages on threads of their own) and the baked-tile reader. Run
// under ThreadSanitizer by scripts/tsan.sh; in every build they check the results.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "city/city_tiles.hpp"
#include "city/tile_file.hpp"
#include "scene/city_loader.hpp"
#include "scene/data_paths.hpp"
#include "scene/tile_reader.hpp"

namespace polis {
namespace {

namespace fs = std::filesystem;

constexpr GeoPoint kMonacoOrigin{43.7384, 7.4246};

struct TiledMonaco {
  LoadedCity whole, tiled;
  std::map<uint64_t, CityMesh> pieces;  // as a renderer would hold them: last one per key
  std::thread::id sink_thread;
  bool sink_on_one_thread = true;
};

const fs::path* monacoFile() {
  static const std::optional<fs::path> found =
      findDataFile("monaco.osm.pbf", fs::path(POLIS_SOURCE_DIR) / "scenes").found;
  return found ? &*found : nullptr;
}

// Loaded once for the tests below (each load takes seconds, many under the sanitizer).
const TiledMonaco& tiledMonaco() {
  static const TiledMonaco loads = [] {
    TiledMonaco m;
    Diagnostics whole_diagnostics, tiled_diagnostics;
    CityOptions options;
    m.whole = loadCity(*monacoFile(), kMonacoOrigin, whole_diagnostics, options);
    options.tile_size_m = 250;
    options.tile_flush_buildings = 64;  // many tiles leave while the file is still read
    options.on_tile_piece = [&m](uint64_t key, const CityMesh& mesh) {
      if (m.pieces.empty()) m.sink_thread = std::this_thread::get_id();
      m.sink_on_one_thread = m.sink_on_one_thread && m.sink_thread == std::this_thread::get_id();
      m.pieces[key] = mesh;
    };
    options.on_tile_removed = [&m](uint64_t key) { m.pieces.erase(key); };
    m.tiled = loadCity(*monacoFile(), kMonacoOrigin, tiled_diagnostics, options);
    return m;
  }();
  return loads;
}

class ThreadedLoads : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!monacoFile()) GTEST_SKIP() << "monaco.osm.pbf not found (../shared/data)";
  }
};

TEST_F(ThreadedLoads, TiledLoadEqualsTheWholeFileLoad) {
  const TiledMonaco& m = tiledMonaco();
  ASSERT_TRUE(m.tiled.streaming.tiled);
  EXPECT_GT(m.tiled.streaming.batches, 0u);
  EXPECT_TRUE(m.sink_on_one_thread);
  EXPECT_EQ(m.sink_thread, std::this_thread::get_id());  // generation runs on the caller's

  std::size_t buildings = 0, indices = 0, facades = 0;
  for (const auto& [key, mesh] : m.pieces) {
    buildings += mesh.buildings.size();
    indices += mesh.indices.size();
    facades += mesh.facades.size();
  }
  EXPECT_GT(m.whole.mesh.buildings.size(), 1000u);
  EXPECT_EQ(buildings, m.whole.mesh.buildings.size());
  EXPECT_EQ(indices, m.whole.mesh.indices.size());
  EXPECT_EQ(facades, m.whole.mesh.facades.size());
  EXPECT_EQ(m.tiled.mesh.buildings.size(), m.whole.mesh.buildings.size());
  EXPECT_EQ(m.tiled.estimated_heights, m.whole.estimated_heights);
  // The stages on their own threads came out the same.
  EXPECT_EQ(m.tiled.ground.indices, m.whole.ground.indices);
  EXPECT_EQ(m.tiled.trees.size(), m.whole.trees.size());
  EXPECT_EQ(m.tiled.furniture.size(), m.whole.furniture.size());
}

TEST_F(ThreadedLoads, TileReaderHandsBackEveryTileWhileTheCallerTakesAndDrops) {
  const TiledMonaco& m = tiledMonaco();
  // The streamed pieces as tile files, one per tile.
  const fs::path dir = fs::temp_directory_path() / "polis_threaded_loads_tiles";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::map<std::pair<int, int>, TileContent> tiles;
  for (const auto& [key, mesh] : m.pieces) {
    const glm::ivec2 tile = tileOfPieceKey(key);
    const auto cell = std::make_pair(tile.x, tile.y);
    TileContent& content = tiles[cell];
    content.tile = {cell.first, cell.second};
    content.pieces.push_back({batchOfPieceKey(key), mesh});
  }
  std::vector<ManifestTile> entries;
  std::vector<fs::path> files;
  for (const auto& [cell, content] : tiles) {
    ManifestTile entry;
    entry.tile = content.tile;
    entry.pieces = uint32_t(content.pieces.size());
    entry.file = "tile_" + std::to_string(entries.size()) + ".tile";
    const std::vector<uint8_t> bytes = encodeTileFile(content);
    std::ofstream(dir / entry.file, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    entry.file_bytes = bytes.size();
    files.push_back(dir / entry.file);
    entries.push_back(entry);
  }
  ASSERT_GT(entries.size(), 4u);

  std::size_t pieces = 0;
  std::set<std::size_t> taken;
  {
    TileReader reader;
    for (std::size_t i = 0; i < entries.size(); ++i) reader.prefetch(i, files[i], entries[i]);
    // Half dropped while the reader works, the rest taken as they come, the last ones waited for.
    std::set<std::size_t> wanted;
    for (std::size_t i = 0; i < entries.size(); i += 2) wanted.insert(i);
    reader.keepOnly(wanted);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (taken.size() < wanted.size() && std::chrono::steady_clock::now() < deadline) {
      for (std::size_t i : wanted) {
        if (taken.count(i)) continue;
        const bool wait = taken.size() + 2 >= wanted.size();
        if (std::optional<DecodedTile> tile = reader.take(i, files[i], entries[i], wait)) {
          EXPECT_TRUE(tile->error.empty()) << tile->error;
          EXPECT_EQ(tile->content.tile, entries[i].tile);
          pieces += tile->content.pieces.size();
          taken.insert(i);
        }
      }
    }
    EXPECT_EQ(taken, wanted);
    // Requests again, then the reader goes while it may still be reading.
    for (std::size_t i = 1; i < entries.size(); i += 2) reader.prefetch(i, files[i], entries[i]);
  }
  std::size_t expected = 0;
  for (std::size_t i : taken) expected += entries[i].pieces;
  EXPECT_EQ(pieces, expected);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace polis
