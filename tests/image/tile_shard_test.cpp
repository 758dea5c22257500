// Sharded bakes (polis bake --shard I/N): shards 0/3, 1/3 and 2/3 baked into one directory
// hold exactly the unsharded bake's files, byte for byte, every shard's manifest names the whole
// city's tile count and bounds, and a shard meshes only its share of the buildings.
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "apps/bake_command.hpp"
#include "scene/session.hpp"
#include "scene/tile_manifest.hpp"

namespace polis {
namespace {

namespace fs = std::filesystem;

constexpr double kTileM = 30;  // small tiles, so a small scene makes several
constexpr uint32_t kShards = 3;

SourceArgs sceneSource(const char* scene) {
  SourceArgs s;
  s.scene = std::string(POLIS_TEST_DATA_DIR) + "/scenes/" + scene;
  s.tile_size_m = kTileM;
  return s;
}

void bakeInto(const char* scene, const fs::path& dir, const std::string& shard) {
  BakeCommand cmd;
  cmd.source = sceneSource(scene);
  cmd.out = dir.string();
  cmd.shard = shard;
  cmd.quiet = true;
  EXPECT_EQ(cmd.run(), 0) << shard;
}

// Every file under dir (manifests aside) by its relative path.
std::map<std::string, std::vector<uint8_t>> bakedFiles(const fs::path& dir) {
  std::map<std::string, std::vector<uint8_t>> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().extension() == ".json") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    files[fs::relative(entry.path(), dir).string()] = {std::istreambuf_iterator<char>(in), {}};
  }
  return files;
}

TEST(TileShard, ShardsTogetherAreTheUnshardedBakeFileForFile) {
  for (const char* scene : {"lights.toml", "roof_gallery.toml", "trees.toml"}) {
    SCOPED_TRACE(scene);
    const fs::path whole = fs::temp_directory_path() / "polis_tile_shard_whole";
    const fs::path parts = fs::temp_directory_path() / "polis_tile_shard_parts";
    fs::remove_all(whole);
    fs::remove_all(parts);
    bakeInto(scene, whole, "0/1");
    for (uint32_t s = 0; s < kShards; ++s) bakeInto(scene, parts, std::to_string(s) + "/3");

    std::string error;
    const auto expected = readManifest(whole / "manifest.json", error);
    ASSERT_TRUE(expected) << error;
    // trees.toml is one tile (its base file is the point); the others spread over the shards.
    if (std::string(scene) != "trees.toml") {
      ASSERT_GE(expected->total_tiles, kShards);
    }
    const auto a = bakedFiles(whole), b = bakedFiles(parts);
    EXPECT_EQ(a.size(), b.size());
    for (const auto& [name, bytes] : a) {
      const auto it = b.find(name);
      ASSERT_NE(it, b.end()) << name;
      EXPECT_EQ(it->second, bytes) << name;
    }
    std::map<std::string, ManifestTile> by_file;
    for (uint32_t s = 0; s < kShards; ++s) {
      const auto m = readManifest(parts / manifestFileName(s, kShards), error);
      ASSERT_TRUE(m) << error;
      EXPECT_EQ(m->total_tiles, expected->total_tiles) << "shard " << s;
      EXPECT_EQ(m->bounds_min, expected->bounds_min) << "shard " << s;
      EXPECT_EQ(m->bounds_max, expected->bounds_max) << "shard " << s;
      EXPECT_EQ(m->base_file.empty(), s != 0);
      for (const ManifestTile& t : m->tiles) {
        EXPECT_EQ(shardOfTile(t.tile, kShards), s) << t.file;
        by_file[t.file] = t;
      }
    }
    ASSERT_EQ(by_file.size(), expected->tiles.size());
    for (const ManifestTile& t : expected->tiles) {
      const ManifestTile& u = by_file[t.file];
      EXPECT_EQ(u.file_bytes, t.file_bytes) << t.file;
      EXPECT_EQ(u.gpu_bytes, t.gpu_bytes) << t.file;
      EXPECT_EQ(u.buildings, t.buildings) << t.file;
      EXPECT_EQ(u.bounds_min, t.bounds_min) << t.file;
      EXPECT_EQ(u.bounds_max, t.bounds_max) << t.file;
    }
    const auto loaded = loadManifests(parts, error);
    ASSERT_TRUE(loaded) << error;
    EXPECT_EQ(loaded->tiles.size(), loaded->total_tiles);
    fs::remove_all(whole);
    fs::remove_all(parts);
  }
}

TEST(TileShard, AShardMeshesOnlyItsShareOfTheBuildings) {
  const SourceArgs source = sceneSource("roof_gallery.toml");
  const CityTileSinks whole_sinks{[](uint64_t, const CityMesh&) {}, [](uint64_t) {}};
  int exit_code = 0;
  auto whole = openSession(source, exit_code, {}, whole_sinks);
  ASSERT_TRUE(whole);
  const std::size_t all = whole->city.streaming.fixup.buildings_meshed;
  ASSERT_GT(all, 0u);
  std::size_t sum = 0, shards_with_work = 0;
  for (uint32_t s = 0; s < kShards; ++s) {
    std::set<uint64_t> keys;
    CityTileSinks sinks{[&](uint64_t key, const CityMesh&) { keys.insert(key); }, [](uint64_t) {}};
    sinks.filter = shardTileFilter(s, kShards);
    auto part = openSession(source, exit_code, {}, sinks);
    ASSERT_TRUE(part);
    const std::size_t meshed = part->city.streaming.fixup.buildings_meshed;
    std::printf("shard %u/%u: %zu of %zu buildings meshed, %zu probed for the bounds\n", s, kShards,
                meshed, all, part->city.streaming.skipped.buildings_probed);
    EXPECT_LT(meshed, all);
    for (const uint64_t key : keys)
      EXPECT_EQ(shardOfTile({int32_t(uint32_t(key >> 40) << 8) >> 8,
                             int32_t(uint32_t((key >> 16) & 0xFFFFFF) << 8) >> 8},
                            kShards),
                s);
    sum += meshed;
    shards_with_work += meshed > 0;
  }
  // Each building is meshed by its own tile's shard only (the scene has no shops, which shard
  // 0 would mesh as well).
  EXPECT_EQ(sum, all);
  EXPECT_GE(shards_with_work, 2u);
}

}  // namespace
}  // namespace polis
