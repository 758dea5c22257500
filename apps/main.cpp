// polis: turn public data into a 3D city and render it.
#include <cmath>
#include <csignal>
#include <cstdio>

#include <CLI/CLI.hpp>

#include "apps/assets_command.hpp"
#include "apps/bake_command.hpp"
#include "apps/commands.hpp"
#include "apps/fly/fly_command.hpp"
#include "apps/grammar_command.hpp"
#include "apps/sim_command.hpp"
#include "engine/memory.hpp"

namespace {

// CLI11's ranges let NaN through (every comparison with it is false): floating options are
// checked for a finite value first, with the option named in the message.
const CLI::Validator kFinite(
    [](const std::string& text) {
      double value = 0;
      if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value))
        return std::string("is not a finite number: ") + text;
      return std::string();
    },
    "FINITE", "Finite");

void addSourceOptions(CLI::App& cmd, polis::SourceArgs& s) {
  cmd.add_option("--scene", s.scene, "Scene file (TOML); default: scenes/aachen.toml");
  cmd.add_option("--osm", s.osm, "OSM file (.osm, .osm.pbf, .osm.bz2) instead of the scene's data");
  cmd.add_option("--view", s.view, "Named camera view of the scene (e.g. overview, dom, markt)");
  cmd.add_option("--camera", s.camera, "LAT,LON,ALT_M,HEADING_DEG,PITCH_DEG,FOV_DEG")
      ->excludes(cmd.get_option("--view"));
  cmd.add_flag("--no-roof-inference", s.no_roof_inference,
               "Draw roofs OSM leaves untagged flat instead of inferring pitched roofs for houses");
  cmd.add_flag("--buildings-only", s.buildings_only,
               "Skip streets, land use and water: buildings on bare ground");
  cmd.add_option("--tile-size", s.tile_size_m,
                 "Stream the city in square tiles of this many metres while the file is read; "
                 "0: parse the whole file first")
      ->capture_default_str()
      ->check(kFinite)
      ->check(CLI::Range(0.0, 100000.0));
}

// Baked tiles instead of the OSM file, for the commands that draw frames.
void addTileOptions(CLI::App& cmd, polis::SourceArgs& s) {
  cmd.add_option("--tiles", s.tiles, "Load the city baked by polis bake into DIR, nearest tiles first");
  cmd.add_option("--budget-mb", s.budget_mb, "With --tiles: GPU memory for resident tiles (MiB)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber)
      ->check(kFinite);
  cmd.add_option("--upload-mb", s.upload_mb_per_frame, "With --tiles: tile uploads per frame (MiB)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber)
      ->check(kFinite);
  cmd.add_option("--repeat", s.repeat, "With --tiles: N copies of the baked city side by side")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
}

void addDeviceOptions(CLI::App& cmd, polis::DeviceArgs& d) {
  cmd.add_flag("--validate", d.validate, "Enable Vulkan validation layers (also POLIS_VALIDATE=1)");
  cmd.add_option("--gpu", d.gpu, "Use the Vulkan device whose name contains NAME");
  cmd.add_option("--gpu-memory", d.memory_limit_mib,
                 "Act as if the device had only MIB of memory (try a small device on a large one)")
      ->check(CLI::Range(uint64_t(64), uint64_t(1) << 20));
}

// Cascaded sun shadow maps (FrameOptions::shadows).
void addShadowOptions(CLI::App& cmd, polis::ShadowOptions& s) {
  cmd.add_option("--shadows", s.enabled, "Cascaded sun shadow maps: on or off")
      ->check(CLI::IsMember({"on", "off"}))
      ->default_str("on");
  cmd.add_option("--shadow-size", s.map_size,
                 "Texels per side of each shadow cascade (64-8192); 0: the image's larger side "
                 "rounded up to a power of two, at most 2048")
      ->capture_default_str()
      ->check(CLI::Range(0, 8192));
}

}  // namespace

int main(int argc, char** argv) {
  // A file size limit (ulimit -f) then fails the write with EFBIG, which the writers report,
  // instead of killing the process half-way through a file.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"Polis: a living 3D city from public data (OSM, DEMs), rendered with Vulkan."};
  app.require_subcommand(1);
  app.footer("Exit codes: 0 ok, 1 warnings (with --strict), 2 unusable input.\n"
             "Map data (c) OpenStreetMap contributors, ODbL.");

  polis::RenderArgs render;
  auto* render_cmd = app.add_subcommand("render", "Render a scene offscreen to a PNG");
  addSourceOptions(*render_cmd, render.source);
  addTileOptions(*render_cmd, render.source);
  addDeviceOptions(*render_cmd, render.device);
  render_cmd->add_option("--size", render.size, "Image size WxH")->capture_default_str();
  render_cmd->add_option("--out", render.out, "Output PNG")->capture_default_str();
  render_cmd->add_flag("--timings", render.timings, "Print GPU milliseconds per pass");
  render_cmd->add_option("--timings-json", render.timings_json, "Write GPU pass timings as JSON");
  render_cmd->add_flag("--no-prepass", render.no_prepass,
                       "Shade without the depth prepass (depth LESS + writes), for comparison");
  // --cull stays accepted: culling is the default now.
  render_cmd->add_flag("--cull", render.cull, "GPU frustum culling and LOD (the default)");
  render_cmd->add_flag("--no-cull", render.no_cull,
                       "Draw everything, without GPU culling and LOD (for comparison)")
      ->excludes("--cull");
  render_cmd->add_flag("--no-lod", render.no_lod,
                       "Cull, but draw trees, furniture and buildings at full detail");
  render_cmd->add_option("--building-lod", render.building_lod_m,
                         "Distances (m) from which buildings draw simplified roofs: NEAR FAR")
      ->expected(2)
      ->capture_default_str()
      ->check(CLI::PositiveNumber)
      ->check(kFinite);
  render_cmd->add_flag("--night", render.night,
                       "After dark: no sun, windows lit by the local hour, shop fronts lit");
  render_cmd->add_flag("--traffic", render.traffic,
                       "Vehicles simulated by SUMO on the streets at the instant (--time, else --hour "
                       "with --night, else noon), after a 15-minute warm-up; also on when the scene's "
                       "[traffic] has enabled = true");
  render_cmd->add_option("--traffic-seed", render.traffic_seed,
                         "Seed of the traffic demand and simulation (default: the scene's, else 42)");
  render_cmd->add_option("--traffic-density", render.traffic_density,
                         "Cars departing per hour per km of lane, the day's mean (default: the scene's, else 10)")
      ->check(CLI::Range(0.1, 10000.0));
  render_cmd->add_option("--hour", render.hour, "Local hour 0-24 for lit windows (with --night)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 24.0))
      ->check(kFinite);
  render_cmd->add_option("--lights", render.lights,
                         "Local lights at night: clustered (Forward+), brute (every light per pixel), off")
      ->capture_default_str()
      ->check(CLI::IsMember({"clustered", "brute", "off"}));
  render_cmd->add_option("--weekday", render.weekday, "0 Monday .. 6 Sunday, for shops' opening_hours")
      ->capture_default_str()
      ->check(CLI::Range(0, 6));
  addShadowOptions(*render_cmd, render.shadows);
  render_cmd->add_flag("--flat-facades", render.flat_facades,
                       "Walls in their colour without facade grammars (comparison mode)");
  render_cmd->add_option("--time", render.environment.time,
                         "Local date and time YYYY-MM-DDTHH:MM[:SS]: the real sun, moon and sky at the "
                         "scene origin (sets --hour and the night lighting)");
  render_cmd->add_option("--tz", render.environment.tz,
                         "Time zone of --time: IANA name (Europe/Berlin) or offset (+02:00)")
      ->capture_default_str();
  render_cmd->add_option("--weather", render.environment.weather,
                         "live (Open-Meteo, cached 30 min), sunny, cloudy, overcast, rain, fog, snow");
  render_cmd->add_option("--weather-url", render.environment.weather_url,
                         "Weather service base URL for --weather live (default $POLIS_WEATHER_URL, "
                         "else Open-Meteo)");
  render_cmd->add_flag("--strict", render.strict, "Exit 1 when any warning was reported");
  render_cmd->add_flag("--quiet", render.quiet, "Only errors on stderr");

  polis::BenchArgs bench;
  auto* bench_cmd = app.add_subcommand(
      "bench", "Import timings and per-pass GPU times per view, with and without prepass");
  addSourceOptions(*bench_cmd, bench.source);
  addDeviceOptions(*bench_cmd, bench.device);
  bench_cmd->add_option("--size", bench.size, "Frame size WxH")->capture_default_str();
  bench_cmd->add_option("--frames", bench.frames, "Timed frames per view and mode")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  bench_cmd->add_option("--out", bench.out, "JSON report")->capture_default_str();
  bench_cmd->add_flag("--cull", bench.cull,
                      "Also measure every view with GPU culling against without");
  bench_cmd->add_flag("--no-cull", bench.no_cull,
                      "Measure the views without GPU culling (culling is the default)");
  bench_cmd->add_flag("--traffic", bench.traffic,
                      "Only the traffic benchmark: SUMO stepping at three demand levels, libsumo vs "
                      "libtraci, the frame with and without vehicles by day and night (bench/README.md)");
  bench_cmd->add_flag("--light-sweep", bench.light_sweep,
                      "Only the lights benchmark: frame time vs 0/1k/10k/50k lights at night, "
                      "clustered and brute force (bench/README.md)");
  bench_cmd->add_option("--brute-max-lights", bench.brute_max_lights,
                        "Light counts above this skip the (slow) brute-force frames")
      ->capture_default_str();
  bench_cmd->add_option("--time", bench.environment.time,
                        "Local date and time YYYY-MM-DDTHH:MM[:SS] of the sun, sky and night lighting (as render)");
  bench_cmd->add_option("--tz", bench.environment.tz, "Time zone of --time")->capture_default_str();
  bench_cmd->add_option("--weather", bench.environment.weather,
                        "live, sunny, cloudy, overcast, rain, fog, snow (as render)");
  bench_cmd->add_option("--weather-url", bench.environment.weather_url, "Weather service for --weather live");
  addShadowOptions(*bench_cmd, bench.shadows);
  bench_cmd->add_option("--path", bench.path,
                        "Fly this camera path (bench/paths/*.json): per-frame pass times for every "
                        "mode and the fill-limit reference; --frames frames spread along it");
  bench_cmd->add_option("--plot", bench.plot, "With --path: PNG of frame time along the path");
  bench_cmd->add_option("--make-path", bench.make_path,
                        "Write a camera path through the scene's named views and exit");
  bench_cmd->add_option("--path-frames", bench.path_frames, "Poses in a path made by --make-path")
      ->capture_default_str()
      ->check(CLI::Range(2, 100000));
  bench_cmd->add_flag("--night", bench.night, "With --path: fly at night (lights on)");
  bench_cmd->add_option("--hour", bench.hour, "Local hour of a --night flight")
      ->capture_default_str()
      ->check(kFinite)
      ->check(CLI::Range(0.0, 24.0));
  bench_cmd->add_flag("--with-brute", bench.with_brute,
                      "With --path: also fly with brute-force lights (very slow on CPU devices)");

  polis::FlyArgs fly;
  auto* fly_cmd = app.add_subcommand(
      "fly", "Fly through a scene in a window (WASD/QE, mouse, wheel; docs/fly.md)");
  addSourceOptions(*fly_cmd, fly.source);
  addTileOptions(*fly_cmd, fly.source);
  addDeviceOptions(*fly_cmd, fly.device);
  fly_cmd->add_option("--size", fly.size, "Window size WxH")->capture_default_str();
  fly_cmd->add_option("--resize-to", fly.resize_to, "With --frames: resize the window to WxH halfway");
  fly_cmd->add_option("--frames", fly.frames, "Render this many frames, then exit (0: until closed)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  fly_cmd->add_option("--screenshot", fly.screenshot, "With --frames: the last frame as PNG");
  fly_cmd->add_option("--path", fly.path, "Play back a camera path (JSON), one pose per frame");
  fly_cmd->add_option("--record", fly.record, "Record a camera path from the first frame (JSON)");
  fly_cmd->add_option("--screenshot-dir", fly.screenshot_dir, "Where F12 writes PNGs")
      ->capture_default_str();
  fly_cmd->add_flag("--no-ui", fly.no_ui, "No panel or overlay: the window shows what polis render writes");
  fly_cmd->add_flag("--walk", fly.walk, "Start in walk mode (eye 1.7 m above the terrain)");
  fly_cmd->add_flag("--flat-facades", fly.flat_facades, "Walls in their colour without grammars");
  fly_cmd->add_flag("--night", fly.night, "Start after dark");
  fly_cmd->add_option("--hour", fly.hour, "Local hour 0-24")
      ->capture_default_str()
      ->check(kFinite)
      ->check(CLI::Range(0.0, 24.0));
  addShadowOptions(*fly_cmd, fly.shadows);
  fly_cmd->add_flag("--strict", fly.strict, "Exit 1 when any warning was reported");
  fly_cmd->add_flag("--quiet", fly.quiet, "Only errors on stderr");

  polis::EvalHeightsArgs eval_heights;
  auto* eval_cmd = app.add_subcommand("eval", "Evaluate estimators against OSM data");
  eval_cmd->require_subcommand(1);
  auto* heights_cmd = eval_cmd->add_subcommand(
      "heights", "Hide a share of known building heights, predict them, compare with the per-type default");
  heights_cmd->add_option("--osm", eval_heights.osm, "OSM file")->required();
  heights_cmd->add_option("--holdout", eval_heights.holdout, "Share of known heights to hide")
      ->capture_default_str()
      ->check(kFinite)
      ->check(CLI::Range(0.01, 0.99));
  heights_cmd->add_option("--seed", eval_heights.seed, "Random seed of the split")->capture_default_str();

  polis::AssetsCommand assets;
  polis::addAssetsCommand(app, assets);

  polis::GrammarCommand grammar;
  polis::addGrammarCommand(app, grammar);

  polis::BakeCommand bake;
  polis::addBakeCommand(app, bake);

  polis::SimCommand sim;
  polis::addSimCommand(app, sim, addSourceOptions);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? polis::kExitOk : polis::kExitUnusable;
  }
  try {
    if (render_cmd->parsed()) return polis::runRender(render);
    if (bench_cmd->parsed()) return polis::runBench(bench);
    if (fly_cmd->parsed()) return polis::runFly(fly);
  } catch (const polis::GpuMemoryExhausted& e) {
    // Where nothing could do with less (the whole city in one upload, the frame's targets);
    // tiled scenes degrade instead (scene/tile_loader.hpp).
    std::fprintf(stderr, "error: %s; a tiled scene (--tile-size) or a smaller --size needs less\n", e.what());
    return polis::kExitUnusable;
  }
  if (heights_cmd->parsed()) return polis::runEvalHeights(eval_heights);
  if (assets.parsed()) return assets.run();
  if (grammar.parsed()) return grammar.run();
  if (bake.parsed()) return bake.run();
  if (sim.parsed()) return sim.run();
  return polis::kExitUnusable;
}
