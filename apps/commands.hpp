#pragma once
// The polis subcommands. Each returns the process exit code:
// 0 ok; 1 warnings with --strict; 2 unusable input (nothing could be rendered).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "apps/environment_args.hpp"
#include "engine/shadow_options.hpp"

namespace polis {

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
  // Tile streaming (apps/tile_streamer.hpp) where the command gives a renderer; 0: parse the
  // whole file first, then stream 4,096-building pieces.
  double tile_size_m = 250;
  // Baked tiles (`polis bake`) instead of generating: loaded by distance from the camera
  // (apps/baked_city.hpp) within budget_mb of GPU memory, upload_mb_per_frame per frame;
  // repeat > 1 lays copies of the city side by side (scale tests).
  std::string tiles;
  double budget_mb = 1024;
  double upload_mb_per_frame = 16;
  uint32_t repeat = 1;
};

struct DeviceArgs {
  bool validate = false;
  std::string gpu;
};

struct RenderArgs {
  SourceArgs source;
  DeviceArgs device;
  std::string size = "1280x720";
  std::string out = "out/render.png";
  bool timings = false;
  std::string timings_json;
  bool no_prepass = false;
  bool cull = false;     // --cull: accepted for older scripts, culling is the default
  bool no_cull = false;  // everything drawn, no culling or LOD (FrameOptions::cull = false)
  bool no_lod = false;   // culling on, every instance at full detail (FrameOptions::lod)
  std::vector<float> building_lod_m{600, 1500};  // FrameOptions::building_lod_distances_m
  bool flat_facades = false;  // walls in their colour, no grammar (the facade baseline)
  bool night = false;         // after dark: no sun, lit windows and shop fronts
  double hour = 21.5;         // local time of day for the lit-window share (with night)
  std::string lights = "clustered";  // clustered | brute | off (engine/light_options.hpp)
  int weekday = 0;                   // 0 Monday .. 6 Sunday
  EnvironmentArgs environment;       // --time, --tz, --weather: sun, sky and weather
  ShadowOptions shadows;             // --shadows on|off, --shadow-size N
  bool strict = false;
  bool quiet = false;
};

struct BenchArgs {
  SourceArgs source;
  DeviceArgs device;
  std::string size = "1280x720";
  int frames = 10;
  std::string out = "out/bench.json";
  bool light_sweep = false;          // the lights benchmark only (apps/light_bench.hpp)
  bool cull = false;     // also measure views culled against not (FrameOptions::cull)
  bool no_cull = false;  // the views' prepass figures without culling
  uint32_t brute_max_lights = 10000;  // brute-force frames only up to this many lights
  // The benchmark flight (apps/flight_bench.hpp): a camera path, a PNG plot, and the modes.
  std::string path;             // fly this path (bench/paths/*.json) instead of the views
  std::string plot;             // PNG of frame time along the path, stacked per pass
  std::string make_path;        // write a path through the scene's views and exit
  int path_frames = 120;        // poses in a made path
  bool night = false;           // the flight at night (lights on), at `hour`
  double hour = 21.5;
  bool with_brute = false;      // also fly with brute-force lights (slow on CPU devices)
  EnvironmentArgs environment;        // --time, --tz, --weather: as polis render
  ShadowOptions shadows;              // --shadows, --shadow-size: as polis render
};

struct EvalHeightsArgs {
  std::string osm;
  double holdout = 0.2;  // share of known heights hidden and predicted
  uint64_t seed = 1;
};

int runRender(const RenderArgs& args);
int runEvalHeights(const EvalHeightsArgs& args);
int runBench(const BenchArgs& args);

// "WxH" -> width, height; std::nullopt when malformed or outside [16, 16384].
std::optional<std::pair<uint32_t, uint32_t>> parseSize(const std::string& text);

}  // namespace polis
