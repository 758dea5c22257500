#pragma once
// Baked tiles (scene/tile_manifest.hpp) onto a renderer by distance from the camera: each
// update() loads the nearest tiles not yet resident, up to an upload budget per frame, and
// keeps the resident set within a GPU memory budget by unloading the farthest tiles when a
// nearer one needs the room. The budget counts the device bytes the renderer allocated for
// each tile (Renderer::setCityPiece's answer); before a tile is loaded its manifest estimate is
// scaled by what the loaded ones actually took. Files are read and decoded ahead on a thread
// of their own (scene/tile_reader.hpp), nearest first, so a frame only uploads. Uploads go
// through the staging ring (no host wait); a replaced piece's buffers go once their copies
// are done. A tile file that is
// missing, truncated or corrupt is reported once (warning "bad-tile", naming the file and
// what was wrong) and never tried again; the others still load.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "scene/tile_manifest.hpp"
#include "scene/tile_reader.hpp"
#include "importers/diagnostics.hpp"

namespace polis {

class Renderer;

struct TileLoaderOptions {
  uint64_t budget_bytes = 1024ull << 20;           // GPU bytes of resident tiles (manifest's gpu_bytes)
  uint64_t upload_bytes_per_frame = 16ull << 20;  // at least one tile per update regardless
  // Copies of the whole baked city laid out in a grid of ceil(sqrt(repeat)) columns, each one
  // the city's extent (in whole tiles, plus one) further east, then north: a synthetic large
  // city for scale tests. Copy 0 is the city where it was baked.
  uint32_t repeat = 1;
  // Tiles read ahead of the nearest one missing; 0: update() reads on the calling thread.
  uint32_t read_ahead = 8;
};

struct TileLoaderStats {
  std::size_t tiles = 0;      // over every copy
  std::size_t resident = 0;
  std::size_t failed = 0;     // bad files, never retried
  uint64_t resident_bytes = 0;  // device bytes the renderer allocated for the resident tiles
  uint64_t resident_manifest_bytes = 0;  // the manifest's estimate of the same tiles
  std::size_t resident_buildings = 0;
  std::size_t total_buildings = 0;
  std::size_t loaded = 0, unloaded = 0;  // over the loader's life
  std::size_t read_ahead = 0;  // loads whose file the reader thread had read before it was needed
  // Loads the device had no memory for (GpuMemoryExhausted): each lowered the resident budget
  // to what was resident then, so the nearest tiles stay and farther ones give way.
  std::size_t out_of_memory = 0;
  uint64_t budget_bytes = 0;  // the budget now
};

struct TileStatus {
  glm::ivec2 tile{0};  // with its copy's offset
  uint32_t copy = 0;
  bool resident = false, failed = false;
  double distance_m = 0;  // from the eye of the last update
  uint64_t device_bytes = 0;  // while resident
};

class TileLoader {
 public:
  // `dir` holds `manifest`'s files (loadManifests). `renderer` and `diagnostics` must outlive
  // the loader.
  TileLoader(Renderer& renderer, const std::filesystem::path& dir, const TileManifest& manifest,
             const TileLoaderOptions& options, Diagnostics& diagnostics);

  // One frame's worth of loading and unloading for a camera at `eye` (local metres): tiles
  // whose file is not read yet are left for a later frame, unless `wait`. Returns the tiles
  // tried this call (loaded or found bad).
  std::size_t update(glm::dvec3 eye, bool wait = false);
  // update() until nothing more would load: what a single offscreen frame needs.
  void settle(glm::dvec3 eye);

  const TileLoaderStats& stats() const { return m_stats; }
  std::vector<TileStatus> status() const;
  // Offset of copy `copy` in local metres (0 for the baked city).
  glm::dvec2 copyOffset(uint32_t copy) const;

 private:
  struct Slot {
    const ManifestTile* entry = nullptr;
    uint32_t copy = 0;
    glm::ivec2 tile{0};  // with the copy's offset
    glm::vec2 lo{0}, hi{0};
    enum class State : uint8_t { Absent, Resident, Failed } state = State::Absent;
    double distance_m = 0;
    std::vector<uint32_t> batches;  // pieces uploaded, while resident
    uint64_t device_bytes = 0;      // allocated for them, while resident
  };
  enum class LoadResult { Resident, BadFile, OutOfMemory };
  LoadResult load(Slot& slot, DecodedTile tile);
  uint64_t estimate(const Slot& slot) const;  // device bytes it will take
  std::size_t index(const Slot& slot) const { return static_cast<std::size_t>(&slot - m_slots.data()); }
  void unload(Slot& slot);

  Renderer& m_renderer;
  std::filesystem::path m_dir;
  TileManifest m_manifest;
  TileLoaderOptions m_options;
  Diagnostics& m_diagnostics;
  glm::ivec2 m_copy_step{0};  // tiles between copies
  std::vector<Slot> m_slots;
  std::vector<Slot*> m_order;  // by distance, refreshed each update
  TileLoaderStats m_stats;
  TileReader m_reader;  // last: its thread reads through m_slots' entries until it stops
};

}  // namespace polis
