#include "scene/baked_city.hpp"
#include "scene/city_inputs.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "scene/facade_shader.hpp"
#include "city/tile_file.hpp"

namespace polis {

namespace fs = std::filesystem;

TileLoaderOptions tileLoaderOptions(const SourceArgs& source) {
  TileLoaderOptions options;
  options.budget_bytes = static_cast<uint64_t>(source.budget_mb * 1024.0 * 1024.0);
  options.upload_bytes_per_frame = static_cast<uint64_t>(source.upload_mb_per_frame * 1024.0 * 1024.0);
  options.repeat = source.repeat;
  return options;
}

namespace {

// The base file into `city`; false (with a warning) when it is missing or bad.
bool loadBase(const fs::path& file, LoadedCity& city, Diagnostics& diagnostics) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  std::string error = "cannot open";
  BaseContent base;
  if (in) {
    std::vector<uint8_t> bytes(static_cast<std::size_t>(in.tellg()));
    in.seekg(0);
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    error = in ? "" : "read failed";
    if (in && decodeBaseFile(bytes, base, error)) error.clear();
  }
  if (!error.empty()) {
    diagnostics.warn("bad-tile", file.string(), error + "; no terrain, ground layers, trees or lights");
    return false;
  }
  city.terrain_chunks = std::move(base.terrain);
  city.ground = std::move(base.ground);
  city.trees = std::move(base.trees);
  city.furniture = std::move(base.furniture);
  for (std::size_t k = 0; k < kTreeModelCount; ++k) {
    city.tree_models.vertices[k] = std::move(base.tree_models[k].vertices);
    city.tree_models.indices[k] = std::move(base.tree_models[k].indices);
  }
  for (std::size_t k = 0; k < kFurnitureKindCount; ++k) {
    city.furniture_models.vertices[k] = std::move(base.furniture_models[k].vertices);
    city.furniture_models.indices[k] = std::move(base.furniture_models[k].indices);
    city.furniture_models.from_file[k] = base.furniture_models[k].from_file;
  }
  city.lights = std::move(base.lights);
  return true;
}

double triangleHeight(const TerrainChunk& chunk, glm::dvec2 p, bool& found) {
  for (std::size_t i = 0; i + 2 < chunk.indices.size(); i += 3) {
    const glm::dvec3 a = chunk.vertices[chunk.indices[i]].position;
    const glm::dvec3 b = chunk.vertices[chunk.indices[i + 1]].position;
    const glm::dvec3 c = chunk.vertices[chunk.indices[i + 2]].position;
    const double det = (b.y - c.y) * (a.x - c.x) + (c.x - b.x) * (a.y - c.y);
    if (det == 0) continue;
    const double l1 = ((b.y - c.y) * (p.x - c.x) + (c.x - b.x) * (p.y - c.y)) / det;
    const double l2 = ((c.y - a.y) * (p.x - c.x) + (a.x - c.x) * (p.y - c.y)) / det;
    const double l3 = 1 - l1 - l2;
    constexpr double kEps = -1e-9;
    if (l1 >= kEps && l2 >= kEps && l3 >= kEps) {
      found = true;
      return l1 * a.z + l2 * b.z + l3 * c.z;
    }
  }
  return 0;
}

}  // namespace

double bakedGroundHeight(std::span<const TerrainChunk> chunks, double x_m, double y_m) {
  if (chunks.empty()) return 0;
  glm::dvec2 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (const TerrainChunk& c : chunks)
    lo = glm::min(lo, glm::dvec2(c.bounds_min)), hi = glm::max(hi, glm::dvec2(c.bounds_max));
  const glm::dvec2 p = glm::clamp(glm::dvec2(x_m, y_m), lo, hi);
  for (const TerrainChunk& c : chunks) {
    if (p.x < c.bounds_min.x || p.x > c.bounds_max.x || p.y < c.bounds_min.y || p.y > c.bounds_max.y)
      continue;
    bool found = false;
    const double z = triangleHeight(c, p, found);
    if (found) return z;
  }
  return 0;
}

std::unique_ptr<BakedCity> loadBakedCityOnGpu(Renderer& renderer, const SourceArgs& source,
                                              const GpuCityOptions& options, int& exit_code) {
  auto city = std::make_unique<BakedCity>();
  const fs::path dir(source.tiles);
  std::string error;
  std::vector<uint32_t> missing;
  auto manifest = loadManifests(dir, error, &missing);
  if (!manifest) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    exit_code = kExitUnusable;
    return nullptr;
  }
  city->manifest = std::move(*manifest);
  city->session = std::make_unique<Session>();
  Session& session = *city->session;
  for (uint32_t s : missing)
    session.diagnostics.warn("bad-tile", dir.string(),
                             "no manifest for shard " + std::to_string(s) + "; its tiles are absent");
  const fs::path scene_file = source.scene.empty() ? fs::path(city->manifest.scene) : fs::path(source.scene);
  try {
    session.scene = loadScene(scene_file);
  } catch (const SceneError& e) {
    // The views are a convenience; --camera and the overview still work without them.
    session.diagnostics.warn("bad-tile", scene_file.string(), std::string(e.what()) + "; no named views");
    session.scene = Scene{};
    session.scene.name = dir.filename().string();
  }
  const GeoPoint origin{city->manifest.origin_lat_deg, city->manifest.origin_lon_deg, 0};
  session.scene.origin = origin;
  session.frame = std::make_unique<LocalFrame>(origin);
  session.city.import.origin = origin;
  session.city.mesh.bounds_min = city->manifest.bounds_min;
  session.city.mesh.bounds_max = city->manifest.bounds_max;

  beginBuildings(renderer);
  if (city->manifest.base_file.empty())
    session.diagnostics.warn("bad-tile", dir.string(), "no base file (shard 0 not baked): bare ground");
  else
    loadBase(dir / city->manifest.base_file, session.city, session.diagnostics);
  setCityGround(renderer, session.city.terrain_chunks, &session.city.ground);
  if (!options.flat_facades)
    useFacadeGrammars(renderer, {}, session.scene.file.empty() ? fs::path() : session.scene.file.parent_path(),
                      session.diagnostics, options.quiet);
  uploadInstances(renderer, session.city);
  city->loader = std::make_unique<TileLoader>(renderer, dir, city->manifest, tileLoaderOptions(source),
                                              session.diagnostics);
  exit_code = kExitOk;
  return city;
}

std::optional<Camera> resolveBakedCamera(const SourceArgs& args, const Session& session,
                                         const TileManifest& manifest, std::string* view_name) {
  std::string name;
  auto camera = resolveCamera(args, session, &name);
  if (!camera) return std::nullopt;
  // resolveCamera saw no terrain: its heights are above z = 0; the overview's are above the
  // ground under the city's centre, the others' above the ground under the camera.
  const auto& chunks = session.city.terrain_chunks;
  const glm::dvec3 centre = (glm::dvec3(manifest.bounds_min) + glm::dvec3(manifest.bounds_max)) * 0.5;
  const glm::dvec2 at = name == "overview" ? glm::dvec2(centre) : glm::dvec2(camera->position);
  camera->position.z += bakedGroundHeight(chunks, at.x, at.y);
  if (view_name) *view_name = name;
  return camera;
}

std::string tileLoaderSummary(const TileLoaderStats& stats, const TileLoaderOptions& options) {
  char line[256];
  std::snprintf(line, sizeof line,
                "tiles: %zu of %zu resident (%zu of %zu buildings), %.1f of %.1f MiB budget on the "
                "device (%.1f MiB by the manifest), %zu bad, %zu loaded (%zu read ahead), %zu unloaded",
                stats.resident, stats.tiles, stats.resident_buildings, stats.total_buildings,
                static_cast<double>(stats.resident_bytes) / (1 << 20),
                static_cast<double>(options.budget_bytes) / (1 << 20),
                static_cast<double>(stats.resident_manifest_bytes) / (1 << 20), stats.failed,
                stats.loaded, stats.read_ahead, stats.unloaded);
  return line;
}

}  // namespace polis
