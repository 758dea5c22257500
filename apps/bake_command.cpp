#include "apps/bake_command.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include <glm/common.hpp>

#include "scene/data_paths.hpp"
#include "scene/session.hpp"
#include "scene/tile_manifest.hpp"
#include "city/shop_lights.hpp"
#include "city/tile_file.hpp"
#include "support/atomic_file.hpp"

namespace polis {
namespace {

namespace fs = std::filesystem;

// The files a bake depends on, resolved as openSession resolves them.
bool bakeSources(const SourceArgs& args, std::vector<fs::path>& files, fs::path& scene_file) {
  try {
    Scene scene = loadScene(args.scene.empty() ? defaultScenePath() : fs::path(args.scene));
    scene_file = fs::absolute(scene.file);
    if (!args.osm.empty()) scene.osm = args.osm;
    const fs::path dir = scene.file.parent_path();
    files.push_back(scene.file);
    const DataLookup osm = findDataFile(scene.osm, dir);
    if (!osm.found) {
      std::fputs(missingDataMessage(scene.osm, osm).c_str(), stderr);
      return false;
    }
    files.push_back(*osm.found);
    for (const auto& dem : scene.dem)
      if (const DataLookup d = findDataFile(dem, dir); d.found) files.push_back(*d.found);
  } catch (const SceneError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return false;
  }
  return true;
}

void growBounds(const CityMesh& mesh, glm::vec3& lo, glm::vec3& hi) {
  for (const CityVertex& v : mesh.vertices) lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
  for (const FacadeFrame& f : mesh.facades) {
    lo = glm::min(lo, glm::min(f.start_base, f.end_top));
    hi = glm::max(hi, glm::max(f.start_base, f.end_top));
  }
}


// What a killed bake left half-written (support/atomic_file.hpp's temporaries).
void removePartialFiles(const fs::path& folder) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with(".") && name.find(".partial-") != std::string::npos) fs::remove(entry.path(), ec);
  }
}

BaseContent baseOf(const LoadedCity& city) {
  BaseContent base;
  base.terrain = city.terrain_chunks;
  base.ground.vertices = city.ground.vertices;
  base.ground.indices = city.ground.indices;
  base.ground.draws = city.ground.draws;
  base.ground.bounds_min = city.ground.bounds_min;
  base.ground.bounds_max = city.ground.bounds_max;
  base.trees = city.trees;
  base.furniture = city.furniture;
  for (std::size_t k = 0; k < kTreeModelCount; ++k)
    base.tree_models.push_back({city.tree_models.vertices[k], city.tree_models.indices[k], false});
  for (std::size_t k = 0; k < kFurnitureKindCount; ++k)
    base.furniture_models.push_back({city.furniture_models.vertices[k],
                                     city.furniture_models.indices[k],
                                     city.furniture_models.from_file[k]});
  base.lights = city.lights;
  return base;
}

// Whether `dir` already holds this shard's bake of exactly these inputs.
bool upToDate(const fs::path& dir, const TileManifest& wanted) {
  std::string error;
  const auto old = readManifest(dir / manifestFileName(wanted.shard, wanted.shard_count), error);
  if (!old || old->generator != wanted.generator || old->format_version != wanted.format_version ||
      old->sources != wanted.sources || old->tile_size_m != wanted.tile_size_m ||
      old->infer_roofs != wanted.infer_roofs || old->buildings_only != wanted.buildings_only)
    return false;
  std::error_code ec;
  for (const ManifestTile& t : old->tiles)
    if (fs::file_size(dir / t.file, ec) != t.file_bytes || ec) return false;
  return old->base_file.empty() || (fs::file_size(dir / old->base_file, ec) == old->base_bytes && !ec);
}

}  // namespace

bool parseShard(const std::string& text, uint32_t& shard, uint32_t& count) {
  unsigned i = 0, n = 0;
  char slash = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%u%c%u%c", &i, &slash, &n, &extra) != 3 || slash != '/' || n == 0 ||
      i >= n)
    return false;
  shard = i, count = n;
  return true;
}

TileFilter shardTileFilter(uint32_t shard, uint32_t count) {
  TileFilter filter;
  if (count <= 1) return filter;
  filter.make_tile = [=](glm::ivec2 tile) { return shardOfTile(tile, count) == shard; };
  if (shard == 0) filter.also_build = mayHaveShopFronts;
  return filter;
}

bool BakeCommand::parsed() const { return cmd && cmd->parsed(); }

void addBakeCommand(CLI::App& app, BakeCommand& c) {
  c.cmd = app.add_subcommand("bake", "Generate the city and write it as baked tile files + manifest");
  c.cmd->add_option("--scene", c.source.scene, "Scene file (TOML); default: scenes/aachen.toml");
  c.cmd->add_option("--osm", c.source.osm, "OSM file instead of the scene's data");
  c.cmd->add_option("--out", c.out, "Directory for the tiles and the manifest")->required();
  c.cmd->add_option("--tile-size", c.source.tile_size_m, "Tile edge in metres")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 100000.0));
  c.cmd->add_option("--shard", c.shard, "Bake only shard I of N (tiles by a hash of their index)")
      ->capture_default_str();
  c.cmd->add_flag("--no-roof-inference", c.source.no_roof_inference, "Untagged roofs flat");
  c.cmd->add_flag("--buildings-only", c.source.buildings_only, "No streets, land use, water, trees");
  c.cmd->add_flag("--force", c.force, "Bake even when the manifest says the bake is up to date");
  c.cmd->add_flag("--strict", c.strict, "Exit 1 when any warning was reported");
  c.cmd->add_flag("--quiet", c.quiet, "Only errors on stderr");
}

int BakeCommand::run() const {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  uint32_t shard = 0, shard_count = 1;
  if (!parseShard(this->shard, shard, shard_count)) {
    std::fprintf(stderr, "error: --shard '%s' is not I/N with 0 <= I < N\n", this->shard.c_str());
    return kExitUnusable;
  }
  std::vector<fs::path> files;
  fs::path scene_file;
  if (!bakeSources(source, files, scene_file)) return kExitUnusable;
  TileManifest manifest;
  manifest.format_version = kTileFormatVersion;
  manifest.scene = scene_file.string();
  manifest.tile_size_m = source.tile_size_m;
  manifest.infer_roofs = !source.no_roof_inference;
  manifest.buildings_only = source.buildings_only;
  manifest.shard = shard;
  manifest.shard_count = shard_count;
  try {
    for (const fs::path& f : files) manifest.sources.push_back(stampSource(f));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitUnusable;
  }
  const fs::path dir(out);
  if (!force && upToDate(dir, manifest)) {
    std::printf("%s: up to date (%s, shard %u/%u)\n", (dir / manifestFileName(shard, shard_count)).string().c_str(),
                kCityGeneratorVersion, shard, shard_count);
    return kExitOk;
  }

  // The final pieces, as the renderer would hold them after the tiled load. A shard makes only
  // its own tiles; shard 0 also meshes the other tiles' shop buildings, since the base file's
  // shop lights come from every shop wall of the city. Shards other than 0 write no base and
  // so skip the city-wide content (ground, trees, furniture).
  std::map<uint64_t, CityMesh> pieces;
  CityTileSinks sinks{[&](uint64_t key, const CityMesh& mesh) {
                        if (mesh.vertices.empty() && mesh.facades.empty()) pieces.erase(key);
                        else pieces[key] = mesh;
                      },
                      [&](uint64_t key) { pieces.erase(key); }};
  sinks.filter = shardTileFilter(shard, shard_count);
  SourceArgs load = source;
  if (shard != 0) load.buildings_only = true;
  int exit_code = kExitOk;
  auto session = openSession(load, exit_code, {}, sinks);
  if (!session) return exit_code;
  manifest.origin_lat_deg = session->city.import.origin.lat_deg;
  manifest.origin_lon_deg = session->city.import.origin.lon_deg;

  std::map<std::pair<int, int>, TileContent> tiles;
  for (auto& [key, mesh] : pieces) {
    const glm::ivec2 tile = tileOfPieceKey(key);
    TileContent& content = tiles[{tile.x, tile.y}];
    content.tile = tile;
    content.pieces.push_back({batchOfPieceKey(key), std::move(mesh)});
  }
  std::error_code ec;
  fs::create_directories(dir / "tiles", ec);
  if (ec) {
    std::fprintf(stderr, "error: cannot create %s: %s\n", (dir / "tiles").string().c_str(), ec.message().c_str());
    return kExitUnusable;
  }
  // The old manifest goes before the first tile is replaced: a bake stopped half-way (killed,
  // disk full) then leaves no manifest describing a mix of old and new tiles, and the next run
  // bakes again instead of finding it up to date. What it listed is kept for the clean-up below.
  std::string error;
  const fs::path manifest_file = dir / manifestFileName(shard, shard_count);
  const std::optional<TileManifest> old_manifest = readManifest(manifest_file, error);
  fs::remove(manifest_file, ec);
  removePartialFiles(dir);
  removePartialFiles(dir / "tiles");
  // The whole city's: this shard's tiles from their meshes, the others' from the probe of
  // their buildings (city/building_bounds.hpp), which gives the same numbers.
  const SkippedTiles& others = session->city.streaming.skipped;
  manifest.bounds_min = glm::vec3(std::numeric_limits<float>::max());
  manifest.bounds_max = glm::vec3(-std::numeric_limits<float>::max());
  if (others.any_bounds) manifest.bounds_min = others.bounds_min, manifest.bounds_max = others.bounds_max;
  manifest.total_tiles = tiles.size() + others.with_geometry.size();
  uint64_t written_bytes = 0;
  for (const auto& [index, content] : tiles) {
    ManifestTile entry;
    entry.tile = content.tile;
    entry.bounds_min = glm::vec3(std::numeric_limits<float>::max());
    entry.bounds_max = glm::vec3(-std::numeric_limits<float>::max());
    for (const TilePiece& p : content.pieces) {
      growBounds(p.mesh, entry.bounds_min, entry.bounds_max);
      entry.gpu_bytes += pieceGpuBytes(p.mesh);
      entry.buildings += static_cast<uint32_t>(p.mesh.buildings.size());
      entry.vertices += static_cast<uint32_t>(p.mesh.vertices.size());
      entry.indices += static_cast<uint32_t>(p.mesh.indices.size());
      entry.facades += static_cast<uint32_t>(p.mesh.facades.size());
    }
    manifest.bounds_min = glm::min(manifest.bounds_min, entry.bounds_min);
    manifest.bounds_max = glm::max(manifest.bounds_max, entry.bounds_max);
    entry.pieces = static_cast<uint32_t>(content.pieces.size());
    entry.file = "tiles/" + std::to_string(content.tile.x) + "_" + std::to_string(content.tile.y) + ".ptile";
    const std::vector<uint8_t> bytes = encodeTileFile(content);
    if (const std::string failed = writeFileAtomically(dir / entry.file, bytes); !failed.empty()) {
      std::fprintf(stderr, "error: %s\n", failed.c_str());
      return kExitUnusable;
    }
    entry.file_bytes = bytes.size();
    written_bytes += bytes.size();
    manifest.tiles.push_back(entry);
  }
  if (shard == 0) {
    manifest.base_file = "base.pbase";
    const std::vector<uint8_t> bytes = encodeBaseFile(baseOf(session->city));
    if (const std::string failed = writeFileAtomically(dir / manifest.base_file, bytes); !failed.empty()) {
      std::fprintf(stderr, "error: %s\n", failed.c_str());
      return kExitUnusable;
    }
    manifest.base_bytes = bytes.size();
    written_bytes += bytes.size();
  }
  // Tiles this shard wrote before and no longer has (the city shrank) go, so no stale file
  // lies about what the manifest holds.
  if (old_manifest) {
    std::set<std::string> now;
    for (const ManifestTile& t : manifest.tiles) now.insert(t.file);
    for (const ManifestTile& t : old_manifest->tiles)
      if (!now.count(t.file)) fs::remove(dir / t.file, ec);
  }
  if (!writeManifest(manifest_file, manifest, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return kExitUnusable;
  }
  if (!quiet) {
    if (session->diagnostics.count()) session->diagnostics.print(stderr);
    std::printf("baked %zu of %zu tiles (shard %u/%u) and %s into %s: %.1f MiB in %.1f s; "
                "%zu buildings meshed, %zu more for the city's bounds\n",
                manifest.tiles.size(), manifest.total_tiles, shard, shard_count,
                shard == 0 ? "the base" : "no base", dir.string().c_str(),
                static_cast<double>(written_bytes) / (1 << 20),
                std::chrono::duration<double>(Clock::now() - start).count(),
                session->city.streaming.fixup.buildings_meshed, others.buildings_probed);
  }
  return strict && session->diagnostics.count() ? kExitWarnings : kExitOk;
}

}  // namespace polis
