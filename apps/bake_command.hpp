#pragma once
// `polis bake --scene FILE --out DIR [--tile-size 250] [--shard I/N]`: the city generated as
// polis render makes it and written as baked tile files (city/tile_file.hpp) with a manifest
// (apps/tile_manifest.hpp), separate from the source data. With --shard I/N only the tiles
// whose index hashes to shard I are written (and the base file by shard 0), so any batch
// scheduler can bake a region on N machines into one directory; the loader unions the shards'
// manifests. A bake whose manifest already names the same generator, format, options and
// sources (size, mtime, hash) with all its files present says 'up to date' and stops.
#include <cstdint>
#include <string>

#include "apps/commands.hpp"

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

// "I/N" with 0 <= I < N; false when malformed.
bool parseShard(const std::string& text, uint32_t& shard, uint32_t& count);

}  // namespace polis
