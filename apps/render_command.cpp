#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "scene/baked_city.hpp"
#include "scene/city_inputs.hpp"
#include "apps/commands.hpp"
#include "scene/gpu_city.hpp"
#include "apps/image_output.hpp"
#include "scene/session.hpp"
#include "scene/stage_report.hpp"
#include "scene/traffic_view.hpp"
#include "support/atomic_file.hpp"

namespace polis {

std::optional<std::pair<uint32_t, uint32_t>> parseSize(const std::string& text) {
  unsigned w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%u%c%u%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X'))
    return std::nullopt;
  if (w < 16 || h < 16 || w > 16384 || h > 16384) return std::nullopt;
  return std::make_pair(w, h);
}

namespace {

void printTimings(const FrameResult& frame) {
  std::fprintf(stderr, "gpu timings (ms):");
  for (const auto& t : frame.timings) std::fprintf(stderr, "  %s %.3f", t.name.c_str(), t.ms);
  std::fprintf(stderr, "\n");
  std::fprintf(stderr, "lights: %u on\n", frame.lights_on);
  for (const auto& c : frame.culling) {
    std::fprintf(stderr, "culling: %s drawn %u of %u (by level %u/%u/%u)", c.name.c_str(),
                 c.drawn, c.total, c.drawn_per_level[0], c.drawn_per_level[1], c.drawn_per_level[2]);
    if (c.indices_drawn > 0)
      std::fprintf(stderr, ", %llu triangles",
                   static_cast<unsigned long long>(c.indices_drawn / 3));
    std::fprintf(stderr, "\n");
  }
}

bool writeTimingsJson(const std::string& file, const FrameResult& frame, const std::string& view,
                      bool prepass, nlohmann::json j, std::string& error) {
  j["view"] = view;
  j["width"] = frame.width;
  j["height"] = frame.height;
  j["prepass"] = prepass;
  for (const auto& t : frame.timings) j["passes_ms"][t.name] = t.ms;
  error = writeFileAtomically(file, j.dump(2) + "\n");
  return error.empty();
}

}  // namespace

int runRender(const RenderArgs& args) {
  const auto size = parseSize(args.size);
  if (!size) {
    std::fprintf(stderr, "error: --size '%s' is not WxH with both in [16, 16384]\n", args.size.c_str());
    return kExitUnusable;
  }
  std::string environment_error;
  const auto environment = parseEnvironmentArgs(args.environment, environment_error);
  if (!environment) {
    std::fprintf(stderr, "error: %s\n", environment_error.c_str());
    return kExitUnusable;
  }
  // The device first, so building geometry streams into device buffers while the rest of the
  // city is still being generated.
  auto renderer = Renderer::create({args.device.validate, args.device.gpu, {}, args.device.memory_limit_mib << 20});
  int exit_code = kExitOk;
  UploadTimes upload;
  const bool time_uploads = args.timings || !args.timings_json.empty();
  // --tiles: a baked city, whose building tiles load nearest first once the camera is known.
  std::unique_ptr<BakedCity> baked;
  std::unique_ptr<Session> session;
  if (args.source.tiles.empty()) {
    session = loadCityOnGpu(*renderer, args.source, {args.flat_facades, args.quiet, time_uploads},
                            exit_code, &upload);
  } else if ((baked = loadBakedCityOnGpu(*renderer, args.source, {args.flat_facades, args.quiet},
                                         exit_code))) {
    session = std::move(baked->session);
  }
  if (!session) return exit_code;

  std::string view_name;
  const auto camera = baked ? resolveBakedCamera(args.source, *session, baked->manifest, &view_name)
                            : resolveCamera(args.source, *session, &view_name);
  if (!camera) return kExitUnusable;
  if (baked) {
    baked->loader->settle(camera->position);
    if (!args.quiet)
      std::fprintf(stderr, "%s\n",
                   tileLoaderSummary(baked->loader->stats(), tileLoaderOptions(args.source)).c_str());
  }

  FrameOptions options;
  options.width = size->first;
  options.height = size->second;
  options.prepass = !args.no_prepass;
  options.cull = !args.no_cull;
  options.lod = !args.no_lod;
  options.building_lod_distances_m[0] = args.building_lod_m.at(0);
  options.building_lod_distances_m[1] = args.building_lod_m.at(1);
  options.night = args.night ? 1.0f : 0.0f;
  options.local_hour = static_cast<float>(args.hour);
  options.weekday = args.weekday;
  parseLightMode(args.lights, options.lights);  // CLI11 checked the value
  options.shadows = args.shadows;
  const std::string sky = applyEnvironment(*environment, session->frame->origin(), options,
                                           session->diagnostics, &options.weekday);
  if (!sky.empty() && !args.quiet) std::fprintf(stderr, "%s\n", sky.c_str());
  const bool traffic = args.traffic || (session->scene.traffic && session->scene.traffic->enabled);
  if (traffic) {
    // One clock: the instant the sun and the weather are for.
    const double hour = environment->local ? environment->local->hourOfDay() : args.night ? args.hour : 12.0;
    const auto started = std::chrono::steady_clock::now();
    TrafficOptions traffic_options = trafficOptionsOf(*session);
    if (args.traffic_seed) traffic_options.seed = *args.traffic_seed;
    if (args.traffic_density) traffic_options.insertion_density = *args.traffic_density;
    const auto traffic_now = simulateTrafficAt(*session, hour * 3600.0, traffic_options, session->diagnostics);
    if (traffic_now) {
      const std::vector<VehicleState>* vehicles = &traffic_now->vehicles;
      const std::vector<SignalHead> heads = signalHeads(session->city, traffic_now->signals);
      showVehicles(*renderer, session->city, *vehicles, heads);
      if (options.night > 0.3f) {  // dusk and night: applyEnvironment sets it from the sun
        std::vector<LightSource> lights = vehicleLights(session->city, *vehicles);
        const std::vector<LightSource> glows = signalLights(session->city, heads);
        lights.insert(lights.end(), glows.begin(), glows.end());
        setCityLights(*renderer, session->city.lights, lights);
      }
      if (!args.quiet)
        std::fprintf(stderr, "traffic: %zu vehicles, %zu signal heads at %02d:%02d (SUMO, %.1f s)\n",
                     vehicles->size(), heads.size(),
                     int(hour), int(std::fmod(hour, 1.0) * 60),
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    }
  }
  FrameResult frame = renderer->render(*camera, options);

  stampAttribution(frame.rgba, frame.width, frame.height, kOsmAttribution);
  std::string error;
  if (!writePng(args.out, frame.rgba, frame.width, frame.height, kOsmAttribution, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return kExitUnusable;
  }
  if (!args.quiet)
    std::fprintf(stderr, "wrote %s (%ux%u, view %s, %s on %s) - %s\n", args.out.c_str(), frame.width,
                 frame.height, view_name.c_str(), options.prepass ? "prepass" : "no prepass",
                 renderer->deviceName().c_str(), kOsmAttribution);
  if (args.timings) {
    printTimings(frame);
    std::fputs(stageReportText(session->city, renderer->gpuMemory(), upload).c_str(), stderr);
  }
  if (!args.timings_json.empty() &&
      !writeTimingsJson(args.timings_json, frame, view_name, options.prepass,
                        stageReportJson(session->city, renderer->gpuMemory(), upload), error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return kExitUnusable;
  }

  if (session->diagnostics.count() && !args.quiet) session->diagnostics.print(stderr);
  const uint32_t validation = renderer->validationMessageCount();
  if (validation) std::fprintf(stderr, "vulkan validation: %u messages\n", validation);
  if (args.strict && (session->diagnostics.count() || validation)) return kExitWarnings;
  return kExitOk;
}

}  // namespace polis
