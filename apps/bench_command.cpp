#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "apps/environment_args.hpp"
#include "scene/city_inputs.hpp"
#include "scene/facade_budget.hpp"
#include "apps/flight_bench.hpp"
#include "engine/modules/facade_module.hpp"
#include "scene/facade_shader.hpp"
#include "apps/light_bench.hpp"
#include "apps/traffic_bench.hpp"
#include "scene/session.hpp"
#include "support/atomic_file.hpp"

namespace polis {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct ModeResult {
  std::map<std::string, std::vector<double>> samples;  // per pass, every timed frame
  std::map<std::string, double> pass_ms;  // medians over frames
  uint64_t color_invocations = 0;  // pipeline statistic (lavapipe counts before the depth test)
  uint64_t color_shaded = 0;       // fragments the colour shaders actually ran for
  uint64_t covered_pixels = 0;
  uint64_t facade_evaluations = 0;  // grammar evaluations (flat mode: visible wall pixels)
  uint32_t detail_instances = 0;    // facade detail meshes drawn
  uint64_t proxy_fragments = 0;     // detail proxy volumes: fragments and grammar evaluations
  uint64_t proxy_evaluations = 0;
  std::vector<CullCount> culling;  // drawn of total per module (GPU culling)
  bool has_statistics = false;     // the fields above were read
};

// Adds `frames` timed frames of one mode to `result` (medians over all its frames so far);
// the first call also reads the statistics.
void sampleMode(Renderer& renderer, const Camera& camera, FrameOptions options, int frames,
                ModeResult& result, bool warm_up = true) {
  if (warm_up) renderer.render(camera, options);  // pipeline caches, first-touch of memory
  for (int i = 0; i < frames; ++i) {
    for (const auto& t : renderer.render(camera, options).timings) result.samples[t.name].push_back(t.ms);
  }
  for (auto& [name, v] : result.samples) result.pass_ms[name] = median(v);
  if (result.has_statistics) return;
  result.has_statistics = true;
  // Statistics in a separate frame so the queries do not perturb the timed ones.
  options.pipeline_statistics = true;
  const FrameResult stats = renderer.render(camera, options);
  result.color_invocations = stats.color_fragment_invocations;
  result.color_shaded = stats.color_shaded_fragments;
  result.covered_pixels = stats.covered_pixels;
  result.facade_evaluations = stats.statistic(kFacadeEvaluations);
  result.detail_instances = uint32_t(stats.statistic(kFacadeDetailInstances));
  result.proxy_fragments = stats.statistic(kFacadeProxyFragments);
  result.proxy_evaluations = stats.statistic(kFacadeProxyEvaluations);
  result.culling = stats.culling;
}

ModeResult measure(Renderer& renderer, const Camera& camera, FrameOptions options, int frames) {
  ModeResult result;
  sampleMode(renderer, camera, options, frames, result);
  return result;
}

nlohmann::json toJson(const ModeResult& r) {
  nlohmann::json j;
  j["passes_ms"] = r.pass_ms;
  if (r.samples.count("color")) j["color_samples_ms"] = r.samples.at("color");
  j["color_fragment_invocations"] = r.color_invocations;
  j["color_shaded_fragments"] = r.color_shaded;
  j["covered_pixels"] = r.covered_pixels;
  j["facade_evaluations"] = r.facade_evaluations;
  j["facade_detail_instances"] = r.detail_instances;
  j["facade_proxy_fragments"] = r.proxy_fragments;
  j["facade_proxy_evaluations"] = r.proxy_evaluations;
  for (const CullCount& c : r.culling)
    j["culling"][c.name] = {{"drawn", c.drawn},
                            {"total", c.total},
                            {"by_level", {c.drawn_per_level[0], c.drawn_per_level[1],
                                          c.drawn_per_level[2]}},
                            {"triangles", c.indices_drawn / 3}};
  j["shading_per_covered_pixel"] =
      r.covered_pixels ? static_cast<double>(r.color_shaded) / r.covered_pixels : 0.0;
  return j;
}

// --time/--tz/--weather as polis render applies them (sun, sky, weather, night lighting);
// the summary goes into the report. Live weather's warnings are printed, not counted.
void applyBenchEnvironment(const EnvironmentChoice& environment, const Session& session,
                           FrameOptions& options, nlohmann::json& report) {
  Diagnostics diagnostics;
  const std::string summary = applyEnvironment(environment, session.frame->origin(), options,
                                               diagnostics, &options.weekday);
  diagnostics.print(stderr);
  if (summary.empty()) return;
  std::fprintf(stderr, "%s\n", summary.c_str());
  report["environment"] = summary;
}

// GPU culling against none on one view, prepass on in both: depth and colour pass times,
// the cull pass's cost (inside "total"), and what each module drew of how many.
void measureCulling(Renderer& renderer, const Camera& camera, FrameOptions options, int frames,
                    const std::string& name, nlohmann::json& report) {
  options.prepass = true;
  options.cull = true;
  ModeResult culled = measure(renderer, camera, options, frames);
  options.cull = false;
  ModeResult all = measure(renderer, camera, options, frames);
  report["views"][name]["culling"] = {{"cull", toJson(culled)}, {"no_cull", toJson(all)}};
  std::string drawn;
  for (const CullCount& c : culled.culling)
    drawn += " " + c.name + " " + std::to_string(c.drawn) + "/" + std::to_string(c.total);
  std::fprintf(stderr,
               "view %-9s culling: depth %.2f vs %.2f ms, color %.2f vs %.2f ms, total %.2f vs "
               "%.2f ms (culled vs not); drawn%s\n",
               name.c_str(), culled.pass_ms["depth"], all.pass_ms["depth"], culled.pass_ms["color"],
               all.pass_ms["color"], culled.pass_ms["total"], all.pass_ms["total"], drawn.c_str());
}

// Lights at night on the scene's markt view (or --view), grammar facades on, as rendered.
int runLightBench(const BenchArgs& args, Renderer& renderer, const Session& session,
                  const EnvironmentChoice& environment, nlohmann::json report,
                  std::pair<uint32_t, uint32_t> size) {
  SourceArgs source = args.source;
  if (source.view.empty() && source.camera.empty()) source.view = "markt";
  std::string name;
  const auto camera = resolveCamera(source, session, &name);
  if (!camera) return kExitUnusable;
  Diagnostics grammar_diagnostics;
  const auto library_dir = std::filesystem::path(POLIS_SOURCE_DIR) / "grammar" / "library";
  useFacadeGrammars(renderer, {library_dir}, {}, grammar_diagnostics, false);
  LightSweepOptions options;
  options.frame.width = size.first;
  options.frame.height = size.second;
  options.frame.night = 1;
  options.frame.local_hour = 21.5f;
  options.frame.shadows = args.shadows;
  applyBenchEnvironment(environment, session, options.frame, report);
  options.frames = args.frames;
  options.brute_max_lights = args.brute_max_lights;
  report["view"] = name;
  report["city_lights"] = lightSummary(session.city.light_stats);
  std::fputs(lightSummary(session.city.light_stats).c_str(), stderr);
  report["light_sweep"] = runLightSweep(renderer, session.city, *camera, options);
  if (const std::string error = writeFileAtomically(args.out, report.dump(2) + "\n"); !error.empty()) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return kExitUnusable;
  }
  std::fprintf(stderr, "wrote %s\n", args.out.c_str());
  return kExitOk;
}

}  // namespace

int runBench(const BenchArgs& args) {
  const auto size = parseSize(args.size);
  if (!size || args.frames < 1) {
    std::fprintf(stderr, "error: need --size WxH and --frames >= 1\n");
    return kExitUnusable;
  }
  std::string environment_error;
  const auto environment = parseEnvironmentArgs(args.environment, environment_error);
  if (!environment) {
    std::fprintf(stderr, "error: %s\n", environment_error.c_str());
    return kExitUnusable;
  }
  int exit_code = kExitOk;
  auto session = openSession(args.source, exit_code);
  if (!session) return exit_code;

  auto renderer = Renderer::create({args.device.validate, args.device.gpu, {}, args.device.memory_limit_mib << 20});
  const auto t0 = std::chrono::steady_clock::now();
  setCity(*renderer, session->city.mesh);
  renderer->finishUploads();
  const auto t1 = std::chrono::steady_clock::now();
  setCityGround(*renderer, session->city.terrain_chunks, &session->city.ground);
  uploadInstances(*renderer, session->city);
  renderer->finishUploads();
  const auto t2 = std::chrono::steady_clock::now();
  const double upload_buildings_s = std::chrono::duration<double>(t1 - t0).count();
  const double upload_ground_s = std::chrono::duration<double>(t2 - t1).count();
  const double upload_s = upload_buildings_s + upload_ground_s;

  nlohmann::json report;
  report["device"] = renderer->deviceName();
  report["scene"] = session->scene.name;
  report["size"] = args.size;
  report["frames"] = args.frames;
  report["buildings"] = session->city.mesh.buildings.size();
  report["triangles"] = session->city.mesh.indices.size() / 3;
  report["import_s"] = {{"parse", session->city.import.parse_seconds},
                        {"geometry", session->city.geometry_seconds},
                        {"terrain", session->city.terrain_seconds},
                        {"ground", session->city.ground_seconds},
                        {"upload_buildings", upload_buildings_s},
                        {"upload_ground", upload_ground_s},
                        {"upload", upload_s},
                        {"total", session->city.import.parse_seconds +
                                      session->city.generation_seconds + upload_s}};
  // Buildings alone (parse + heights/roofs/geometry + upload) is the figure the foundation
  // targets; ground layers and terrain are reported beside it.
  report["buildings_to_gpu_s"] =
      session->city.import.parse_seconds + session->city.geometry_seconds + upload_buildings_s;
  std::fprintf(stderr,
               "import: parse %.3f s, building geometry %.3f s, building upload %.3f s -> buildings "
               "GPU-resident after %.3f s (%zu buildings, %zu triangles); terrain %.3f s, ground "
               "layers %.3f s, ground upload %.3f s\n",
               session->city.import.parse_seconds, session->city.geometry_seconds,
               upload_buildings_s, report["buildings_to_gpu_s"].get<double>(),
               session->city.mesh.buildings.size(), session->city.mesh.indices.size() / 3,
               session->city.terrain_seconds, session->city.ground_seconds, upload_ground_s);

  if (args.light_sweep) return runLightBench(args, *renderer, *session, *environment, report, *size);
  if (args.traffic) {
    const auto camera = resolveCamera(args.source, *session);
    if (!camera) return kExitUnusable;
    TrafficBenchOptions traffic;
    traffic.frame.width = size->first;
    traffic.frame.height = size->second;
    traffic.frames = args.frames;
    report["traffic"] = runTrafficBench(*renderer, *session, *camera, traffic);
    if (const std::string error = writeFileAtomically(args.out, report.dump(2) + "\n"); !error.empty()) {
      std::fprintf(stderr, "error: %s\n", error.c_str());
      return kExitUnusable;
    }
    std::fprintf(stderr, "wrote %s\n", args.out.c_str());
    return kExitOk;
  }
  if (!args.make_path.empty()) {
    const CameraPath path = pathThroughViews(*session, args.source.scene, args.path_frames);
    if (path.poses.empty()) {
      std::fprintf(stderr, "error: %s has no named views to fly through\n", args.source.scene.c_str());
      return kExitUnusable;
    }
    saveCameraPath(args.make_path, path);
    std::fprintf(stderr, "wrote %s (%zu poses)\n", args.make_path.c_str(), path.poses.size());
    return kExitOk;
  }
  if (!args.path.empty()) return runFlightBench(args, *renderer, *session, report, *size);

  std::vector<std::string> views;
  if (!args.source.view.empty()) views.push_back(args.source.view);
  else for (const auto& [name, v] : session->scene.views) views.push_back(name);
  if (views.empty()) views.push_back("");

  FrameOptions options;
  options.width = size->first;
  options.height = size->second;
  options.shadows = args.shadows;
  applyBenchEnvironment(*environment, *session, options, report);
  for (const auto& view : views) {
    SourceArgs source = args.source;
    source.view = view;
    std::string name;
    const auto camera = resolveCamera(source, *session, &name);
    if (!camera) return kExitUnusable;
    options.cull = !args.no_cull;
    options.prepass = true;
    ModeResult with = measure(*renderer, *camera, options, args.frames);
    options.prepass = false;
    ModeResult without = measure(*renderer, *camera, options, args.frames);
    const double color_with = with.pass_ms.count("color") ? with.pass_ms.at("color") : 0;
    const double color_without = without.pass_ms.count("color") ? without.pass_ms.at("color") : 0;
    const double ratio = color_without > 0 ? color_with / color_without : 0;
    report["views"][name] = {{"prepass", toJson(with)},
                             {"no_prepass", toJson(without)},
                             {"color_ratio_prepass_vs_none", ratio}};
    std::fprintf(stderr,
                 "view %-9s prepass: depth %.2f ms color %.2f ms total %.2f ms | no prepass: color "
                 "%.2f ms total %.2f ms | color ratio %.2f | shading/pixel %.2f vs %.2f\n",
                 name.c_str(), with.pass_ms["depth"], color_with, with.pass_ms["total"],
                 color_without, without.pass_ms["total"], ratio,
                 toJson(with)["shading_per_covered_pixel"].get<double>(),
                 toJson(without)["shading_per_covered_pixel"].get<double>());
    if (args.cull) measureCulling(*renderer, *camera, options, args.frames, name, report);
  }
  // Facades: grammar against flat walls, same views, same run, prepass on in both.
  Diagnostics grammar_diagnostics;
  const auto library_dir = std::filesystem::path(POLIS_SOURCE_DIR) / "grammar" / "library";
  if (useFacadeGrammars(*renderer, {library_dir}, {}, grammar_diagnostics, false)) {
    const auto library = grammar::loadLibrary({library_dir});
    const FacadeBudget budget = measureFacadeBudget(
        session->city.mesh, library.library,
        std::filesystem::path(POLIS_SOURCE_DIR) / "assets" / "facade" / "catalogue.toml");
    const double ratio = budget.grammar_bytes + budget.asset_library_bytes > 0
                             ? budget.explicit_bytes /
                                   double(budget.grammar_bytes + budget.asset_library_bytes)
                             : 0;
    report["facades"]["memory"] = {{"walls", budget.walls},
                                   {"grammar_frame_bytes", budget.grammar_bytes},
                                   {"asset_library_bytes", budget.asset_library_bytes},
                                   {"asset_cells_city", budget.asset_cells},
                                   {"explicit_geometry_bytes", budget.explicit_bytes},
                                   {"explicit_vs_grammar_ratio", ratio},
                                   {"sampled_walls", budget.sampled_walls}};
    std::fprintf(stderr,
                 "facades: %llu walls, %.1f MiB of frames + %.2f MiB of assets vs %.0f MiB as "
                 "explicit geometry (%.0f asset cells) -> %.0fx less\n",
                 static_cast<unsigned long long>(budget.walls), budget.grammar_bytes / 1048576.0,
                 budget.asset_library_bytes / 1048576.0, budget.explicit_bytes / 1048576.0,
                 budget.asset_cells, ratio);
    // The library, its shader and its assets are set up once for all views; the pipelines
    // without grammars only after every view's alternating frames.
    options.prepass = true;
    std::vector<std::pair<std::string, Camera>> cameras;
    for (const auto& view : views) {
      SourceArgs source = args.source;
      source.view = view;
      std::string name;
      const auto camera = resolveCamera(source, *session, &name);
      if (!camera) return kExitUnusable;
      cameras.emplace_back(name, *camera);
    }
    // Grammar and flat frames alternate frame by frame (flat: the same renderer drawing its
    // walls without the grammar), so a machine whose speed drifts during the run (a shared CPU)
    // biases neither side of the ratio; each pair's ratio is kept too. Afterwards the flat
    // frames are measured once more with no grammar pipeline at all, as a user without grammars
    // has the renderer: on CPU devices shader variants are compiled and cached per context, so
    // this shows whether the grammar's presence alone changes what the other draws cost.
    std::vector<ModeResult> grammar_modes(cameras.size()), no_proxy_modes(cameras.size()),
        flat_modes(cameras.size()), flat_alone_modes(cameras.size());
    std::vector<std::vector<double>> pair_ratios(cameras.size());
    FrameOptions no_proxies = options;  // what conservative detail visibility costs
    no_proxies.modules.set(FacadeFrameOptions{.detail_proxies = false});
    FrameOptions flat = options;
    flat.modules.set(FacadeFrameOptions{.grammars = false});
    for (std::size_t v = 0; v < cameras.size(); ++v) {
      const Camera& camera = cameras[v].second;
      sampleMode(*renderer, camera, options, 0, grammar_modes[v]);
      sampleMode(*renderer, camera, no_proxies, 0, no_proxy_modes[v]);
      sampleMode(*renderer, camera, flat, 0, flat_modes[v]);
      for (int i = 0; i < args.frames; ++i) {
        sampleMode(*renderer, camera, options, 1, grammar_modes[v], false);
        sampleMode(*renderer, camera, flat, 1, flat_modes[v], false);
        sampleMode(*renderer, camera, no_proxies, 1, no_proxy_modes[v], false);
        const auto& g = grammar_modes[v].samples["color"];
        const auto& f = flat_modes[v].samples["color"];
        if (!g.empty() && !f.empty() && f.back() > 0) pair_ratios[v].push_back(g.back() / f.back());
      }
    }
    renderer->module<FacadeModule>().setColorShader({});
    for (std::size_t v = 0; v < cameras.size(); ++v)
      sampleMode(*renderer, cameras[v].second, options, args.frames, flat_alone_modes[v]);
    for (std::size_t v = 0; v < cameras.size(); ++v) {
      const std::string& name = cameras[v].first;
      const ModeResult& grammar_mode = grammar_modes[v];
      const ModeResult& flat_mode = flat_modes[v];
      const ModeResult& no_proxy_mode = no_proxy_modes[v];
      const ModeResult& flat_alone_mode = flat_alone_modes[v];
      const double color_flat_alone =
          flat_alone_mode.pass_ms.count("color") ? flat_alone_mode.pass_ms.at("color") : 0;
      const double pair_ratio = median(pair_ratios[v]);
      // A shared CPU only ever slows a frame down: the fastest frame of each mode is the
      // closest to what the pass itself costs.
      const auto fastest = [](const ModeResult& m) {
        const auto it = m.samples.find("color");
        return it == m.samples.end() || it->second.empty()
                   ? 0.0
                   : *std::min_element(it->second.begin(), it->second.end());
      };
      const double best_ratio =
          fastest(flat_mode) > 0 ? fastest(grammar_mode) / fastest(flat_mode) : 0;
      const double color_no_proxy =
          no_proxy_mode.pass_ms.count("color") ? no_proxy_mode.pass_ms.at("color") : 0;
      const double color_grammar = grammar_mode.pass_ms.count("color") ? grammar_mode.pass_ms.at("color") : 0;
      const double color_flat = flat_mode.pass_ms.count("color") ? flat_mode.pass_ms.at("color") : 0;
      const double per_pixel = flat_mode.facade_evaluations
                                   ? double(grammar_mode.facade_evaluations) / flat_mode.facade_evaluations
                                   : 0;
      report["facades"]["views"][name] = {
          {"grammar", toJson(grammar_mode)},
          {"flat", toJson(flat_mode)},
          {"color_ratio_grammar_vs_flat", color_flat > 0 ? color_grammar / color_flat : 0},
          {"color_ratio_pairs", pair_ratios[v]},
          {"color_ratio_pairs_median", pair_ratio},
          {"color_ratio_fastest_frames", best_ratio},
          {"flat_without_grammar_pipelines", toJson(flat_alone_mode)},
          {"color_ratio_grammar_vs_flat_without_grammar_pipelines",
           color_flat_alone > 0 ? color_grammar / color_flat_alone : 0},
          {"visible_wall_pixels", flat_mode.facade_evaluations},
          {"grammar_evaluations", grammar_mode.facade_evaluations},
          {"evaluations_per_wall_pixel", per_pixel},
          {"detail_instances", grammar_mode.detail_instances},
          {"asset_cells_city", budget.asset_cells},
          {"without_proxies", toJson(no_proxy_mode)},
          {"proxy_color_ratio", color_no_proxy > 0 ? color_grammar / color_no_proxy : 0},
          {"proxy_evaluations_per_wall_evaluation",
           grammar_mode.facade_evaluations
               ? double(grammar_mode.proxy_evaluations) / grammar_mode.facade_evaluations
               : 0}};
      std::fprintf(stderr,
                   "view %-9s detail proxies: %llu fragments, %llu evaluations (%.1f%% of the "
                   "walls'), %u vs %u detail meshes, color %.2f vs %.2f ms without\n",
                   name.c_str(), static_cast<unsigned long long>(grammar_mode.proxy_fragments),
                   static_cast<unsigned long long>(grammar_mode.proxy_evaluations),
                   grammar_mode.facade_evaluations
                       ? 100.0 * grammar_mode.proxy_evaluations / grammar_mode.facade_evaluations
                       : 0.0,
                   grammar_mode.detail_instances, no_proxy_mode.detail_instances, color_grammar,
                   color_no_proxy);
      std::fprintf(stderr,
                   "view %-9s facades: color %.2f ms grammar vs %.2f ms flat (%.2fx, pairs %.2fx, "
                   "fastest frames %.2fx; %.2f ms flat without grammar pipelines); %llu "
                   "evaluations for %llu visible wall pixels (%.2f each); %u detail meshes drawn "
                   "of %.0f in the city\n",
                   name.c_str(), color_grammar, color_flat,
                   color_flat > 0 ? color_grammar / color_flat : 0, pair_ratio, best_ratio,
                   color_flat_alone,
                   static_cast<unsigned long long>(grammar_mode.facade_evaluations),
                   static_cast<unsigned long long>(flat_mode.facade_evaluations), per_pixel,
                   grammar_mode.detail_instances, budget.asset_cells);
    }
  }
  if (const std::string error = writeFileAtomically(args.out, report.dump(2) + "\n"); !error.empty()) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return kExitUnusable;
  }
  std::fprintf(stderr, "wrote %s\n", args.out.c_str());
  return kExitOk;
}

}  // namespace polis
