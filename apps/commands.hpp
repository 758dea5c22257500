#pragma once
// The polis subcommands. Each returns the process exit code:
// scene/source.hpp's exit codes: 0 ok; 1 warnings with --strict; 2 unusable input.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "apps/environment_args.hpp"
#include "scene/source.hpp"
#include "engine/shadow_options.hpp"

namespace polis {

struct DeviceArgs {
  bool validate = false;
  std::string gpu;
  uint64_t memory_limit_mib = 0;  // --gpu-memory; 0: the device's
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
  bool traffic = false;              // SUMO's vehicles at the instant (scene/traffic_view.hpp)
  // Over the scene's [traffic] settings, which are over the defaults.
  std::optional<unsigned> traffic_seed;
  std::optional<double> traffic_density;  // cars departing per hour per km of lane, the day's mean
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
  bool traffic = false;              // the traffic benchmark only (apps/traffic_bench.hpp)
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
