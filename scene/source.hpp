#pragma once
// What a scene is loaded from, as every command names it (a scene file, an ad-hoc OSM
// extract or baked tiles, a view or camera), and the exit codes loading can end in.
#include <cstdint>
#include <string>

namespace polis {

// 0 ok; 1 warnings with --strict; 2 unusable input (nothing could be rendered).
inline constexpr int kExitOk = 0;
inline constexpr int kExitWarnings = 1;
inline constexpr int kExitUnusable = 2;

struct SourceArgs {
  std::string scene;   // scene TOML; empty: the default scene unless --osm is given
  std::string osm;     // ad-hoc OSM file instead of a scene
  std::string view;    // named view of the scene
  std::string camera;  // LAT,LON,ALT_M,HEADING_DEG,PITCH_DEG,FOV_DEG
  bool no_roof_inference = false;  // draw untagged roofs flat, exactly as OSM says
  bool buildings_only = false;     // no streets, land use or water (and no time spent on them)
  // Tile streaming (scene/tile_streamer.hpp) where the command gives a renderer; 0: parse the
  // whole file first, then stream 4,096-building pieces.
  double tile_size_m = 250;
  // Baked tiles (`polis bake`) instead of generating: loaded by distance from the camera
  // (scene/baked_city.hpp) within budget_mb of GPU memory, upload_mb_per_frame per frame;
  // repeat > 1 lays copies of the city side by side (scale tests).
  std::string tiles;
  double budget_mb = 1024;
  double upload_mb_per_frame = 16;
  uint32_t repeat = 1;
};

}  // namespace polis
