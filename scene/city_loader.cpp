#include "scene/city_loader.hpp"
#include "scene/city_inputs.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <glm/common.hpp>
#include <limits>

#include "scene/data_paths.hpp"
#include "scene/tile_streamer.hpp"
#include "city/terrain_drape.hpp"

namespace polis {

// Terrain for the whole import (DEM mosaic, grid, chunks, sea); sets terrain_seconds.
void buildTerrainStage(LoadedCity& city, const CityOptions& options, Diagnostics& diagnostics);
// Heights from neighbours, then roof inference, over the import's buildings (timed).
void finishBuildingRecords(LoadedCity& city, const CityOptions& options);

// Ground layers, trees and furniture on their own threads beside the buildings: they read
// streets, areas and the terrain and write only their own parts of `city`.
class SideStages {
 public:
  void start(LoadedCity& city, const CityOptions& options);
  // Waits; their warnings follow `diagnostics`' own, in a fixed order.
  void join(LoadedCity& city, Diagnostics& diagnostics);

 private:
  Diagnostics m_ground_diagnostics, m_tree_diagnostics, m_furniture_diagnostics;
  std::future<std::pair<GroundMesh, double>> m_ground;
  std::future<double> m_trees, m_furniture;
};

namespace {

class ProgressLine {
 public:
  explicit ProgressLine(std::string label)
      : m_label(std::move(label)), m_enabled(isatty(STDERR_FILENO)),
        m_start(std::chrono::steady_clock::now()) {}
  ~ProgressLine() {
    if (m_shown) std::fprintf(stderr, "\r%s: done%20s\n", m_label.c_str(), "");
  }
  void update(double fraction) {
    if (!m_enabled) return;
    // Short imports stay quiet: a line that flashes for 200 ms is noise.
    if (std::chrono::steady_clock::now() - m_start < std::chrono::seconds(1)) return;
    m_shown = true;
    std::fprintf(stderr, "\r%s: %3d%%", m_label.c_str(), static_cast<int>(fraction * 100));
    std::fflush(stderr);
  }

 private:
  std::string m_label;
  bool m_enabled;
  bool m_shown = false;
  std::chrono::steady_clock::time_point m_start;
};

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// SRTM and most DEMs give the open sea as 0 m; terrain up to this high above it is drawn as sea.
constexpr double kSeaLevelToleranceM = 1.0;

// Terrain over the city plus kTerrainMarginM, grown to whole chunks: then every grid cell is
// whole, and the ground layers cut along its lines lie exactly on it (city/terrain_drape.hpp).
LocalBounds terrainExtent(const OsmImportResult& import, const TerrainOptions& options) {
  return terrainExtentFor(cityExtent(import), options);
}

GroundMesh buildGround(const OsmImportResult& import, const Terrain& terrain,
                       Diagnostics& diagnostics) {
  GroundLayerOptions options;
  options.sea_extent = terrain.extent();
  if (!terrain.isFlat()) {
    options.ground_height = [&terrain](double x, double y) {
      return terrain.surfaceHeightAt(x, y);
    };
    // Drape cells on the terrain's own grid lines: fewer cuts left for the fitting below.
    options.drape_cell_m = terrain.spacingM();
  }
  GroundMesh ground = buildGroundLayers(import, diagnostics, options);
  conformGroundToTerrain(ground, terrain);
  return ground;
}

}  // namespace

LocalBounds cityExtent(const OsmImportResult& import) {
  glm::dvec2 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  auto add = [&](glm::dvec2 p) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  };
  for (const BuildingRecord& b : import.buildings)
    for (const Polygon& polygon : b.polygons)
      for (const glm::dvec2& p : polygon.outer) add(p);
  for (const StreetNode& n : import.street_nodes) add(n.position);
  if (!(hi.x > lo.x && hi.y > lo.y)) return {{-0.5, -0.5}, {0.5, 0.5}};
  return {lo, hi};
}

LocalBounds terrainExtentFor(const LocalBounds& city_bounds, const TerrainOptions& options) {
  const LocalBounds city = city_bounds.expanded(kTerrainMarginM);
  const double chunk = options.chunk_size_m;
  return {{std::floor(city.min.x / chunk) * chunk, std::floor(city.min.y / chunk) * chunk},
          {std::ceil(city.max.x / chunk) * chunk, std::ceil(city.max.y / chunk) * chunk}};
}

void buildTerrainStage(LoadedCity& city, const CityOptions& city_options,
                       Diagnostics& diagnostics) {
  const auto start = Clock::now();
  TerrainOptions terrain_options;
  const LocalBounds extent = terrainExtent(city.import, terrain_options);
  DemLoadOptions dem_options;
  dem_options.area = extent;
  city.dem = std::make_unique<DemMosaic>(
      loadDemMosaic(city_options.dem_files, city.import.origin, diagnostics, dem_options));
  city.terrain = std::make_unique<Terrain>(*city.dem, extent, diagnostics, terrain_options);
  if (!city.terrain->isFlat()) {
    city.terrain_chunks = city.terrain->buildChunks();
    // Coastlines draw the sea exactly (ground layers); without them the DEM's 0 m guesses it.
    if (city.import.coastlines.empty())
      paintSea(city.terrain_chunks, kSeaLevelToleranceM - city.dem->originElevation(),
               groundMaterialColour(GroundMaterial::Water));
  }
  city.terrain_seconds = secondsSince(start);
  city.memory.push_back(sampleRss("terrain"));
}

void finishBuildingRecords(LoadedCity& city, const CityOptions& options) {
  auto start = Clock::now();
  city.estimated_heights = estimateMissingHeights(city.import.buildings);
  city.heights_seconds = secondsSince(start);
  start = Clock::now();
  if (options.infer_roofs) city.inferred_roofs = inferMissingRoofShapes(city.import.buildings);
  city.roofs_seconds = secondsSince(start);
}

void SideStages::start(LoadedCity& city, const CityOptions& city_options) {
  // Own diagnostics per stage, appended after the buildings', keep the order stable.
  if (city_options.ground_layers) {
    m_ground = std::async(std::launch::async, [&] {
      const auto ground_start = Clock::now();
      GroundMesh mesh = buildGround(city.import, *city.terrain, m_ground_diagnostics);
      return std::make_pair(std::move(mesh), secondsSince(ground_start));
    });
  }
  if (city_options.trees) {
    m_trees = std::async(std::launch::async, [&] {
      const auto trees_start = Clock::now();
      const Terrain* terrain = city.terrain.get();
      GroundHeightFn ground_height;
      if (!terrain->isFlat())
        ground_height = [terrain](double x, double y) { return terrain->surfaceHeightAt(x, y); };
      city.trees = placeVegetation(city.import.trees, city.import.tree_rows, city.import.areas,
                                   {}, ground_height, &city.tree_stats);
      if (!city.trees.empty())
        city.tree_models = loadTreeModels(city_options.scene_dir, m_tree_diagnostics);
      return secondsSince(trees_start);
    });
  }
  if (city_options.furniture && !city.import.furniture.empty()) {
    m_furniture = std::async(std::launch::async, [&] {
      const auto furniture_start = Clock::now();
      const Terrain* terrain = city.terrain.get();
      GroundHeightFn ground_height;
      if (!terrain->isFlat())
        ground_height = [terrain](double x, double y) { return terrain->surfaceHeightAt(x, y); };
      const DataLookup lookup = findDataFile(kFurnitureCatalogueName, city_options.scene_dir);
      const FurnitureCatalogue catalogue =
          lookup.found ? loadFurnitureCatalogue(*lookup.found, m_furniture_diagnostics)
                       : defaultFurnitureCatalogue();
      city.furniture_models =
          loadFurnitureModels(catalogue, city_options.scene_dir, m_furniture_diagnostics);
      city.furniture_styles = placementStyles(catalogue, city.furniture_models);
      city.furniture = placeFurniture(city.import.furniture, city.import.streets,
                                      city.import.street_nodes, city.furniture_styles,
                                      ground_height, &city.furniture_stats);
      return secondsSince(furniture_start);
    });
  }
}

void SideStages::join(LoadedCity& city, Diagnostics& diagnostics) {
  auto append = [&](const Diagnostics& from) {
    for (const Diagnostic& d : from.all()) diagnostics.warn(d.kind, d.where, d.message);
  };
  if (m_trees.valid()) {
    city.trees_seconds = m_trees.get();
    append(m_tree_diagnostics);
  }
  if (m_furniture.valid()) {
    city.furniture_seconds = m_furniture.get();
    append(m_furniture_diagnostics);
  }
  if (m_ground.valid()) {
    std::tie(city.ground, city.ground_seconds) = m_ground.get();
    append(m_ground_diagnostics);
  }
  city.memory.push_back(sampleRss("ground layers, trees, furniture"));
}

LoadedCity loadCity(const std::filesystem::path& osm, std::optional<GeoPoint> origin,
                    Diagnostics& diagnostics, const CityOptions& city_options) {
  if (city_options.tile_size_m > 0 && city_options.on_tile_piece)
    return loadCityTiled(osm, origin, diagnostics, city_options);
  LoadedCity city;
  {
    ProgressLine progress("importing " + osm.filename().string());
    OsmImportOptions options;
    options.origin = origin;
    options.progress = [&](double f) { progress.update(f); };
    city.import = importOsm(osm, options, diagnostics);
  }
  city.memory.push_back(sampleRss("parse"));
  runCityStages(city, city_options, diagnostics, [&](LoadedCity& c) {
    c.mesh = buildCity(c.import.buildings, osm.filename().string(), diagnostics, &c.stats,
                       c.terrain.get(), city_options.on_building_chunk);
  });
  return city;
}

void runCityStages(LoadedCity& city, const CityOptions& options, Diagnostics& diagnostics,
                   const std::function<void(LoadedCity&)>& make_buildings) {
  const auto start = Clock::now();
  buildTerrainStage(city, options, diagnostics);
  SideStages side;
  side.start(city, options);

  const auto geometry_start = Clock::now();
  finishBuildingRecords(city, options);
  const auto buildings_start = Clock::now();
  make_buildings(city);
  city.buildings_seconds = secondsSince(buildings_start);
  city.geometry_seconds = secondsSince(geometry_start);
  city.memory.push_back(sampleRss("buildings"));

  side.join(city, diagnostics);
  city.generation_seconds = secondsSince(start);
}

std::string generationSummary(const LoadedCity& city) {
  char line[512];
  const int n = std::snprintf(
      line, sizeof line,
      "generated: %zu buildings, %zu heights estimated from neighbours, roofs inferred: "
      "%zu gabled (%zu terraced), %zu hipped; %zu roof fallbacks\n",
      city.mesh.buildings.size(), city.estimated_heights, city.inferred_roofs.gabled,
      city.inferred_roofs.terraced, city.inferred_roofs.hipped, city.stats.roof_fallbacks);
  const bool flat = !city.terrain || city.terrain->isFlat();
  std::snprintf(line + n, sizeof line - n,
                "generated in %.2f s: terrain %s %.2f s, then buildings %.2f s beside ground "
                "layers %.2f s (%zu triangles)\n",
                city.generation_seconds, flat ? "flat" : "from DEM", city.terrain_seconds,
                city.geometry_seconds, city.ground_seconds, city.ground.indices.size() / 3);
  std::string summary = line;
  summary += streamingSummary(city.streaming);
  if (!city.lights.lights.empty()) summary += lightSummary(city.light_stats);
  if (!city.trees.empty()) {
    std::snprintf(line, sizeof line,
                  "trees: %zu (%zu mapped, %zu in rows, %zu in forests%s) in %.2f s\n",
                  city.trees.size(), city.tree_stats.mapped, city.tree_stats.in_rows,
                  city.tree_stats.in_forests, city.tree_stats.capped ? ", capped" : "",
                  city.trees_seconds);
    summary += line;
  }
  if (!city.furniture.empty()) {
    summary += "furniture: " + std::to_string(city.furniture.size()) + " (";
    bool first = true;
    for (std::size_t kind = 0; kind < kFurnitureKindCount; ++kind) {
      if (city.furniture_stats.per_kind[kind] == 0) continue;
      summary += (first ? "" : ", ") + std::to_string(city.furniture_stats.per_kind[kind]) + " " +
                 std::string(kFurnitureKindNames[kind]);
      first = false;
    }
    std::snprintf(line, sizeof line, ") in %.2f s\n", city.furniture_seconds);
    summary += line;
  }
  return summary;
}

void uploadInstances(Renderer& renderer, const LoadedCity& city) {
  const FurnitureDraws furniture = furnitureDraws(city.furniture_models, city.furniture);
  uploadTrees(renderer, city.tree_models, city.trees, furniture.meshes);
  setCityLights(renderer, city.lights);
}

}  // namespace polis
