#include "apps/light_bench.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <vector>

#include <glm/geometric.hpp>

#include "scene/city_lights.hpp"
#include "scene/city_inputs.hpp"
#include "engine/camera.hpp"

namespace polis {
namespace {

constexpr uint32_t kCounts[] = {0, 1000, 10000, 50000};

struct Timing {
  double total = 0, color = 0, clusters = 0, detail = 0;
  uint32_t lights_on = 0;
};

double medianOf(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

Timing measure(Renderer& renderer, const Camera& camera, const FrameOptions& options, int frames) {
  std::map<std::string, std::vector<double>> samples;
  Timing t;
  t.lights_on = renderer.render(camera, options).lights_on;  // warm-up
  for (int i = 0; i < frames; ++i)
    for (const PassTiming& p : renderer.render(camera, options).timings) samples[p.name].push_back(p.ms);
  t.total = medianOf(samples["total"]);
  t.color = medianOf(samples["color"]);
  t.clusters = medianOf(samples["clusters"]);
  t.detail = medianOf(samples["detail"]);
  return t;
}

nlohmann::json toJson(const Timing& t) {
  return {{"total_ms", t.total}, {"color_ms", t.color}, {"clusters_ms", t.clusters},
          {"detail_ms", t.detail}, {"lights_on", t.lights_on}};
}

}  // namespace

nlohmann::json runLightSweep(Renderer& renderer, const LoadedCity& city, const Camera& camera,
                             const LightSweepOptions& options) {
  const FrameOptions& base = options.frame;
  // The city's lights on at this hour, nearest the camera first: those are the ones a view
  // of a given light count would show.
  std::vector<LightSource> on;
  for (const LightSource& light : city.lights.lights)
    if (lightIsOn(city.lights, light, base.night, base.local_hour, base.weekday)) on.push_back(light);
  const glm::vec3 eye(camera.position);
  std::sort(on.begin(), on.end(), [&](const LightSource& a, const LightSource& b) {
    return glm::distance(a.position, eye) < glm::distance(b.position, eye);
  });
  // Synthetic lights spread over the ground the view looks at.
  const glm::dvec3 forward = cameraForward(camera);
  const glm::dvec2 ahead = glm::dvec2(camera.position) + glm::normalize(glm::dvec2(forward) + 1e-9) * 150.0;
  const double ground = on.empty() ? camera.position.z - 20 : double(on.front().position.z) - 6;
  const std::vector<LightSource> synthetic =
      syntheticLights(kCounts[3], ahead.x, ahead.y, ground, 450, 7);

  nlohmann::json report;
  report["city_lights_on"] = on.size();
  report["city_lights_total"] = city.lights.lights.size();
  double clustered_zero = 0, color_zero_clustered = 0, color_zero_brute = 0;
  for (const uint32_t count : kCounts) {
    std::vector<LightSource> lights(on.begin(), on.begin() + std::min<std::size_t>(count, on.size()));
    const std::size_t from_city = lights.size();
    for (std::size_t i = 0; lights.size() < count; ++i) lights.push_back(synthetic[i]);
    setCityLights(renderer, {}, lights);

    FrameOptions frame = base;
    frame.lights = LightMode::Clustered;
    const Timing clustered = measure(renderer, camera, frame, options.frames);
    frame.read_clusters = true;
    const FrameResult lists = renderer.render(camera, frame);
    frame.read_clusters = false;
    uint64_t listed = 0, non_empty = 0, most = 0;
    for (uint32_t c : lists.clusters.counts) {
      listed += c;
      non_empty += c > 0;
      most = std::max<uint64_t>(most, c);
    }
    nlohmann::json entry;
    entry["lights"] = count;
    entry["from_city"] = from_city;
    entry["clustered"] = toJson(clustered);
    entry["clusters"] = {{"non_empty", non_empty},
                         {"mean_lights_per_non_empty", non_empty ? double(listed) / non_empty : 0.0},
                         {"max_lights", most},
                         {"overflowed", lists.clusters.overflowed}};
    if (count == 0) {
      clustered_zero = clustered.total;
      color_zero_clustered = clustered.color;
    }
    entry["clustered_vs_zero"] = clustered_zero > 0 ? clustered.total / clustered_zero : 0;
    const double clustered_loop = std::max(clustered.color - color_zero_clustered, 0.0) + clustered.clusters;
    entry["clustered_light_loop_ms"] = clustered_loop;
    std::fprintf(stderr,
                 "lights %6u (%zu city): clustered total %.1f ms (x%.2f of 0 lights), colour %.1f ms, "
                 "cluster build %.2f ms; clusters non-empty %llu, mean %.1f, max %llu, overflowed %u\n",
                 count, from_city, clustered.total, entry["clustered_vs_zero"].get<double>(),
                 clustered.color, clustered.clusters, (unsigned long long)non_empty,
                 entry["clusters"]["mean_lights_per_non_empty"].get<double>(), (unsigned long long)most,
                 lists.clusters.overflowed);
    if (count <= options.brute_max_lights) {
      frame.lights = LightMode::Brute;
      const Timing brute = measure(renderer, camera, frame, options.brute_frames);
      if (count == 0) color_zero_brute = brute.color;
      const double brute_loop = std::max(brute.color - color_zero_brute, 0.0);
      entry["brute"] = toJson(brute);
      entry["brute_light_loop_ms"] = brute_loop;
      entry["brute_vs_clustered_light_loop"] = clustered_loop > 0 ? brute_loop / clustered_loop : 0;
      std::fprintf(stderr, "lights %6u: brute total %.1f ms, colour %.1f ms; light loop %.1f ms vs %.1f ms clustered (x%.1f)\n",
                   count, brute.total, brute.color, brute_loop, clustered_loop,
                   entry["brute_vs_clustered_light_loop"].get<double>());
    }
    report["runs"].push_back(entry);
  }
  setCityLights(renderer, city.lights);
  return report;
}

}  // namespace polis
