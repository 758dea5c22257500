#include "scene/stage_report.hpp"

#include <cstdio>

#include "scene/tile_streamer.hpp"

namespace polis {
namespace {

constexpr double kMiB = 1024.0 * 1024.0;

std::size_t terrainTriangles(const LoadedCity& city) {
  std::size_t n = 0;
  for (const TerrainChunk& chunk : city.terrain_chunks) n += chunk.indices.size() / 3;
  return n;
}

}  // namespace

nlohmann::json stageReportJson(const LoadedCity& city, const GpuMemoryReport& gpu,
                               const UploadTimes& upload) {
  nlohmann::json j;
  j["stages_s"] = {{"parse", city.import.parse_seconds},
                   {"terrain", city.terrain_seconds},
                   {"ground_layers", city.ground_seconds},
                   {"heights", city.heights_seconds},
                   {"roofs", city.roofs_seconds},
                   {"buildings", city.buildings_seconds},
                   {"trees", city.trees_seconds},
                   {"furniture", city.furniture_seconds},
                   {"upload_buildings", upload.buildings_s},
                   {"upload_ground_and_instances", upload.ground_s},
                   {"generation_wall", city.generation_seconds}};
  // Walls are quads drawn from their facade frames: two triangles each.
  j["triangles"] = {{"buildings", city.mesh.indices.size() / 3 + 2 * city.mesh.facades.size()},
                    {"terrain", terrainTriangles(city)},
                    {"ground_layers", city.ground.indices.size() / 3}};
  nlohmann::json furniture = nlohmann::json::object();
  for (std::size_t k = 0; k < kFurnitureKindCount; ++k)
    if (city.furniture_stats.per_kind[k])
      furniture[std::string(kFurnitureKindNames[k])] = city.furniture_stats.per_kind[k];
  j["instances"] = {{"buildings", city.mesh.buildings.size()},
                    {"walls", city.mesh.facades.size()},
                    {"trees", city.trees.size()},
                    {"furniture", city.furniture.size()},
                    {"furniture_by_kind", furniture}};
  nlohmann::json kinds = nlohmann::json::object();
  for (const auto& k : gpu.kinds)
    kinds[k.name] = {{"live_mib", k.live_bytes / kMiB}, {"peak_mib", k.peak_bytes / kMiB}};
  j["gpu_memory"] = {{"kinds", kinds},
                     {"peak_total_mib", gpu.peak_total_bytes / kMiB},
                     {"blocks_mib", gpu.block_bytes / kMiB}};
  nlohmann::json rss = nlohmann::json::array();
  for (const RssSample& r : city.memory)
    rss.push_back({{"stage", r.stage}, {"current_mib", r.current_bytes / kMiB},
                   {"peak_mib", r.peak_bytes / kMiB}});
  j["host_memory"] = {{"stages", rss}, {"peak_rss_mib", peakRssBytes() / kMiB}};
  const StreamTimings& s = city.streaming;
  if (s.tiled) {
    j["streaming"] = {{"tile_size_m", s.tile_size_m},
                      {"pieces_while_parsing", s.batches},
                      {"first_tile_handed_over_s", s.first_tile_handed_s},
                      {"first_tile_uploaded_s", s.first_tile_uploaded_s},
                      {"parse_finished_s", s.parse_finished_s},
                      {"all_done_s", s.all_done_s},
                      {"tiles", s.fixup.tiles},
                      {"tiles_regenerated", s.fixup.regenerated},
                      {"tiles_emptied", s.fixup.removed}};
  }
  return j;
}

std::string stageReportText(const LoadedCity& city, const GpuMemoryReport& gpu,
                            const UploadTimes& upload) {
  char line[768];
  std::string out;
  std::snprintf(line, sizeof line,
                "stages (s): parse %.3f, terrain %.3f, ground layers %.3f, heights %.3f, roofs "
                "%.3f, buildings %.3f, trees %.3f, furniture %.3f, upload %.3f + %.3f\n",
                city.import.parse_seconds, city.terrain_seconds, city.ground_seconds,
                city.heights_seconds, city.roofs_seconds, city.buildings_seconds,
                city.trees_seconds, city.furniture_seconds, upload.buildings_s, upload.ground_s);
  out += line;
  out += streamingSummary(city.streaming);
  std::snprintf(line, sizeof line,
                "triangles: buildings %zu, terrain %zu, ground layers %zu; instances: %zu "
                "buildings, %zu walls, %zu trees, %zu furniture\n",
                city.mesh.indices.size() / 3 + 2 * city.mesh.facades.size(),
                terrainTriangles(city), city.ground.indices.size() / 3, city.mesh.buildings.size(),
                city.mesh.facades.size(), city.trees.size(), city.furniture.size());
  out += line;
  out += "gpu memory (MiB, live/peak):";
  for (const auto& k : gpu.kinds)
    if (k.peak_bytes) {
      std::snprintf(line, sizeof line, " %s %.1f/%.1f", k.name.c_str(), k.live_bytes / kMiB,
                    k.peak_bytes / kMiB);
      out += line;
    }
  std::snprintf(line, sizeof line, "; peak total %.1f, blocks %.1f\n", gpu.peak_total_bytes / kMiB,
                gpu.block_bytes / kMiB);
  out += line;
  out += "host memory (MiB, rss/peak at stage end):";
  for (const RssSample& r : city.memory) {
    std::snprintf(line, sizeof line, " %s %.0f/%.0f;", r.stage.c_str(), r.current_bytes / kMiB,
                  r.peak_bytes / kMiB);
    out += line;
  }
  std::snprintf(line, sizeof line, " peak %.0f\n", peakRssBytes() / kMiB);
  out += line;
  return out;
}

}  // namespace polis
