#include "apps/flight_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "apps/bench_plot.hpp"
#include "scene/facade_shader.hpp"
#include "support/atomic_file.hpp"

namespace polis {
namespace {

double ease(double t) { return t * t * (3 - 2 * t); }

double lerpAngle(double a, double b, double t) {
  const double d = std::remainder(b - a, 360.0);
  return std::fmod(a + d * t + 360.0, 360.0);
}

struct Mode {
  std::string name;
  FrameOptions options;
};

struct FrameSample {
  std::map<std::string, double> pass_ms;
  double cpu_ms = 0;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

CameraPath pathThroughViews(const Session& session, const std::string& scene, int frames) {
  CameraPath path;
  path.scene = scene;
  std::vector<Camera> stops;
  for (const auto& [name, geo] : session.scene.views) {
    SourceArgs source;
    source.view = name;
    if (const auto camera = resolveCamera(source, session)) stops.push_back(*camera);
  }
  if (stops.empty() || frames < 1) return path;
  if (stops.size() == 1) stops.push_back(stops.front());
  const int legs = int(stops.size()) - 1;
  for (int f = 0; f < frames; ++f) {
    const double along = frames > 1 ? double(f) / (frames - 1) * legs : 0;
    const int leg = std::min(int(along), legs - 1);
    const double t = ease(along - leg);
    const Camera& a = stops[leg];
    const Camera& b = stops[leg + 1];
    CameraPose pose;
    pose.time_s = f / 30.0;
    pose.camera = a;
    pose.camera.position = a.position + (b.position - a.position) * t;
    pose.camera.heading_deg = lerpAngle(a.heading_deg, b.heading_deg, t);
    pose.camera.pitch_deg = a.pitch_deg + (b.pitch_deg - a.pitch_deg) * t;
    pose.camera.fov_deg = a.fov_deg + (b.fov_deg - a.fov_deg) * t;
    path.poses.push_back(pose);
  }
  return path;
}

int runFlightBench(const BenchArgs& args, Renderer& renderer, const Session& session,
                   nlohmann::json report, std::pair<uint32_t, uint32_t> size) {
  CameraPath path;
  try {
    path = loadCameraPath(args.path);
  } catch (const CameraPathError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitUnusable;
  }
  if (path.poses.empty()) {
    std::fprintf(stderr, "error: %s: the path has no poses\n", args.path.c_str());
    return kExitUnusable;
  }
  Diagnostics grammar_diagnostics;
  useFacadeGrammars(renderer, {std::filesystem::path(POLIS_SOURCE_DIR) / "grammar" / "library"},
                    {}, grammar_diagnostics, true);

  // Frames spread evenly along the path: all of it on a fast device, a sample on a slow one.
  const std::size_t count =
      std::min<std::size_t>(path.poses.size(), std::size_t(std::max(args.frames, 1)));
  std::vector<std::size_t> frames;
  for (std::size_t i = 0; i < count; ++i)
    frames.push_back(count > 1 ? i * (path.poses.size() - 1) / (count - 1) : 0);

  FrameOptions base;
  base.width = size.first;
  base.height = size.second;
  base.night = args.night ? 1.0f : 0.0f;
  base.local_hour = float(args.hour);
  base.shadows = args.shadows;
  std::vector<Mode> modes{{"as_rendered", base}};
  Mode no_prepass{"no_prepass", base};
  no_prepass.options.prepass = false;
  modes.push_back(no_prepass);
  Mode unculled{"no_culling", base};
  unculled.options.cull = false;
  modes.push_back(unculled);
  if (args.with_brute) {
    Mode brute{"lights_brute", base};
    brute.options.lights = LightMode::Brute;
    modes.push_back(brute);
  }
  Mode fill{"fill_reference", base};
  fill.options.fill_reference = true;
  modes.push_back(fill);

  std::map<std::string, std::vector<FrameSample>> samples;
  for (const Mode& mode : modes) {
    renderer.render(path.cameraAt(frames.front()), mode.options);  // warm-up
    for (std::size_t frame : frames) {
      const auto start = std::chrono::steady_clock::now();
      const FrameResult result = renderer.render(path.cameraAt(frame), mode.options);
      FrameSample sample;
      sample.cpu_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      for (const PassTiming& t : result.timings) sample.pass_ms[t.name] = t.ms;
      samples[mode.name].push_back(sample);
    }
    std::fprintf(stderr, "flight %-14s %zu frames\n", mode.name.c_str(), frames.size());
  }

  auto series = [&](const std::string& mode, const std::string& pass) {
    std::vector<double> v;
    for (const FrameSample& s : samples[mode])
      v.push_back(pass == "cpu" ? s.cpu_ms : (s.pass_ms.count(pass) ? s.pass_ms.at(pass) : 0.0));
    return v;
  };
  const double fill_total = median(series("fill_reference", "total"));
  nlohmann::json modes_json;
  for (const Mode& mode : modes) {
    nlohmann::json m, per_frame = nlohmann::json::array();
    std::map<std::string, std::vector<double>> by_pass;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const FrameSample& s = samples[mode.name][i];
      per_frame.push_back({{"frame", frames[i]}, {"cpu_ms", s.cpu_ms}, {"passes_ms", s.pass_ms}});
      for (const auto& [pass, ms] : s.pass_ms) by_pass[pass].push_back(ms);
    }
    for (const auto& [pass, v] : by_pass) m["median_ms"][pass] = median(v);
    m["median_cpu_ms"] = median(series(mode.name, "cpu"));
    const double total = median(series(mode.name, "total"));
    m["total_vs_fill_reference"] = fill_total > 0 ? total / fill_total : 0;
    m["frames"] = per_frame;
    modes_json[mode.name] = m;
    std::fprintf(stderr, "flight %-14s median GPU %.2f ms (%.2fx the fill reference), CPU %.2f ms\n",
                 mode.name.c_str(), total, fill_total > 0 ? total / fill_total : 0.0,
                 median(series(mode.name, "cpu")));
  }
  report["flight"] = {{"path", args.path}, {"poses", path.poses.size()},
                      {"frames_measured", frames.size()}, {"modes", modes_json}};

  if (!args.plot.empty()) {
    FramePlot plot;
    plot.title = "polis bench flight: " + std::filesystem::path(args.path).filename().string() + " at " +
                 std::to_string(size.first) + "x" + std::to_string(size.second) + " on " +
                 renderer.deviceName();
    std::vector<double> other = series("as_rendered", "total");
    for (const std::string pass : {"clusters", "shadows", "depth", "color", "detail"}) {
      std::vector<double> v = series("as_rendered", pass);
      if (std::all_of(v.begin(), v.end(), [](double x) { return x == 0; })) continue;
      for (std::size_t i = 0; i < other.size(); ++i) other[i] -= v[i];
      plot.stacked.push_back({pass, v});
    }
    plot.stacked.push_back({"other", other});
    plot.lines.push_back({"no prepass (total)", series("no_prepass", "total")});
    plot.lines.push_back({"no culling (total)", series("no_culling", "total")});
    plot.lines.push_back({"fill reference", series("fill_reference", "total")});
    plot.lines.push_back({"CPU frame", series("as_rendered", "cpu")});
    if (args.with_brute) plot.lines.push_back({"brute lights", series("lights_brute", "total")});
    std::string error;
    if (std::filesystem::path(args.plot).has_parent_path())
      std::filesystem::create_directories(std::filesystem::path(args.plot).parent_path());
    if (!writeFramePlot(args.plot, plot, 1000, 420, error)) {
      std::fprintf(stderr, "error: %s\n", error.c_str());
      return kExitUnusable;
    }
    std::fprintf(stderr, "wrote %s\n", args.plot.c_str());
  }
  if (const std::string error = writeFileAtomically(args.out, report.dump(2) + "\n"); !error.empty()) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return kExitUnusable;
  }
  std::fprintf(stderr, "wrote %s\n", args.out.c_str());
  return kExitOk;
}

}  // namespace polis
