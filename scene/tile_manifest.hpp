#pragma once
// The manifest of a baked city (`polis bake`, docs/tile-format.md): JSON beside the tile
// files naming the generator and format versions, the sources the city was made from (size,
// mtime, hash), the options that shape it, the local frame's origin and every tile file with
// its bytes and counts. A shard writes its own manifest (manifest-I-of-N.json; manifest.json
// when unsharded); the loader unions every manifest* file of the directory.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace polis {

// Bumped whenever city generation changes what it makes from the same sources, so bakes made
// by an older generator are redone (the tile layout has its own kTileFormatVersion).
inline constexpr const char* kCityGeneratorVersion = "polis-city-1";

struct SourceStamp {
  std::string path;  // absolute
  uint64_t bytes = 0;
  int64_t mtime_ns = 0;
  std::string hash;  // FNV-1a 64 of the contents, 16 hex digits
  bool operator==(const SourceStamp&) const = default;
};

// Throws std::runtime_error when the file cannot be read.
SourceStamp stampSource(const std::filesystem::path& file);

struct ManifestTile {
  glm::ivec2 tile{0};
  std::string file;  // relative to the manifest's directory
  uint64_t file_bytes = 0;
  uint64_t gpu_bytes = 0;  // pieceGpuBytes summed over the pieces
  uint32_t pieces = 0, buildings = 0, vertices = 0, indices = 0, facades = 0;
  glm::vec3 bounds_min{0}, bounds_max{0};  // local metres, over the pieces' meshes
};

struct TileManifest {
  std::string generator = kCityGeneratorVersion;
  uint32_t format_version = 0;
  std::vector<SourceStamp> sources;  // scene file, OSM file, DEMs
  std::string scene;                 // the scene file the views come from (absolute)
  double origin_lat_deg = 0, origin_lon_deg = 0;
  double tile_size_m = 0;
  bool infer_roofs = true, buildings_only = false;
  uint32_t shard = 0, shard_count = 1;
  std::string base_file;  // city-wide content; written by shard 0 only
  uint64_t base_bytes = 0;
  glm::vec3 bounds_min{0}, bounds_max{0};  // all buildings of the city (every shard)
  std::size_t total_tiles = 0;             // tiles of the whole city, over every shard
  std::vector<ManifestTile> tiles;         // this shard's
};

std::string manifestFileName(uint32_t shard, uint32_t shard_count);
// Shard of a tile: a hash of its index, so neighbouring tiles spread over the shards.
uint32_t shardOfTile(glm::ivec2 tile, uint32_t shard_count);

bool writeManifest(const std::filesystem::path& file, const TileManifest& manifest,
                   std::string& error);
std::optional<TileManifest> readManifest(const std::filesystem::path& file, std::string& error);

// Every shard's manifest of `dir` unioned: one manifest with all tiles (shard 0 of 1). Fails
// when there is none, when one is unreadable or when they disagree (generator, format, origin,
// tile size, shard count); `missing` lists the shards with no manifest (their tiles are absent).
std::optional<TileManifest> loadManifests(const std::filesystem::path& dir, std::string& error,
                                          std::vector<uint32_t>* missing = nullptr);

}  // namespace polis
