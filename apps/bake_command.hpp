#pragma once
// `polis bake --scene FILE --out DIR [--tile-size 250] [--shard I/N]`: the city generated as
// polis render makes it and written as baked tile files (city/tile_file.hpp) with a manifest
// (scene/tile_manifest.hpp), separate from the source data. With --shard I/N only the tiles
// whose index hashes to shard I are generated and written (and the base file by shard 0), so
// any batch scheduler can bake a region on N machines into one directory, each doing about 1/N
// of the building meshes; the loader unions the shards' manifests. Every shard still reads the
// whole file and processes every building record (heights from neighbours, roofs, bases), so
// its tiles are byte for byte those of an unsharded bake, and writes the whole city's bounds
// and tile count (city/building_bounds.hpp). Shard 0 also makes the ground, trees, furniture
// and lights of the base file, and meshes the shop buildings of all tiles for the shop lights;
// the other shards skip all of that. A bake whose manifest already names the same generator, format, options and
// sources (size, mtime, hash) with all its files present says 'up to date' and stops.
#include <cstdint>
#include <string>

#include "apps/commands.hpp"
#include "city/city_tiles.hpp"

namespace CLI {
class App;
}

namespace polis {

struct BakeCommand {
  CLI::App* cmd = nullptr;
  SourceArgs source;
  std::string out;
  std::string shard = "0/1";  // I/N
  bool force = false;         // bake even when up to date
  bool strict = false;
  bool quiet = false;
  bool parsed() const;
  // 0 written or up to date; 1 warnings with --strict; 2 unusable input or unwritable output.
  int run() const;
};

// Registers `bake` on `app`; `cmd` must outlive parsing.
void addBakeCommand(CLI::App& app, BakeCommand& cmd);

// What shard I of N generates: its own tiles (shardOfTile), and for shard 0 also the other
// tiles' shop buildings, whose walls the base file's shop lights come from. No filter for N 1.
TileFilter shardTileFilter(uint32_t shard, uint32_t count);

// "I/N" with 0 <= I < N; false when malformed.
bool parseShard(const std::string& text, uint32_t& shard, uint32_t& count);

}  // namespace polis
