#pragma once
// OSM file (+ DEMs) -> records -> terrain, ground layers and city mesh, with timings, a
// progress line and the import summary.
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "city/city_builder.hpp"
#include "city/city_mesh.hpp"
#include "city/ground_layers.hpp"
#include "city/height_estimator.hpp"
#include "city/roof_inference.hpp"
#include "city/terrain.hpp"
#include "city/vegetation.hpp"
#include "apps/furniture_models.hpp"
#include "apps/tree_models.hpp"
#include "city/street_furniture.hpp"
#include "importers/dem_reader.hpp"
#include "importers/diagnostics.hpp"
#include "importers/osm_import.hpp"

namespace polis {

// Terrain reaches this far beyond the city's buildings and streets: far enough that views
// from outside the city (Monaco's from the sea) stand over terrain and its edge lies in haze.
inline constexpr double kTerrainMarginM = 3000;

struct LoadedCity {
  OsmImportResult import;
  std::unique_ptr<DemMosaic> dem;    // heights the terrain samples; lives as long as it
  std::unique_ptr<Terrain> terrain;  // flat when the scene has no DEM covering it
  std::vector<TerrainChunk> terrain_chunks;  // empty on flat ground: the renderer's flat quad
  GroundMesh ground;                         // draped on the terrain
  CityMesh mesh;                             // buildings standing on the terrain
  CityBuildStats stats;
  std::size_t estimated_heights = 0;  // buildings without height/levels, height from neighbours
  RoofInferenceStats inferred_roofs;
  std::vector<TreeInstance> trees;  // mapped trees, tree rows and forests, on the terrain
  VegetationStats tree_stats;
  TreeModelMeshes tree_models;
  double trees_seconds = 0;     // tree placement and model loading
  std::vector<FurnitureInstance> furniture;  // lamps, signals, benches, ... on the terrain
  FurnitureStats furniture_stats;
  FurnitureModelMeshes furniture_models;
  double furniture_seconds = 0;  // catalogue, placement and model loading
  double geometry_seconds = 0;  // buildings: heights, roofs, meshes
  double terrain_seconds = 0;   // DEM reading, terrain grid and chunks
  double ground_seconds = 0;    // ground layers, fitted to the terrain (beside the buildings)
  double generation_seconds = 0;  // all of it, wall clock after the import
};

// Throws OsmImportError when the file is unusable. Prints a progress line on stderr for
// imports longer than a second when stderr is a terminal.
struct CityOptions {
  bool infer_roofs = true;  // pitched roofs for untagged houses (city/roof_inference.hpp)
  // DEM files, already resolved. Empty: flat ground, no notice. Files that cover none of the
  // city: flat ground and one "dem-no-coverage" notice (loadDemMosaic).
  std::vector<std::filesystem::path> dem_files;
  bool ground_layers = true;  // streets, areas, water, markings (city/ground_layers.hpp)
  bool trees = true;          // trees, tree rows and forests (city/vegetation.hpp)
  bool furniture = true;      // street furniture (city/street_furniture.hpp)
  std::filesystem::path scene_dir;  // where the data lookup starts for the tree models
  // Receives building geometry in pieces while the rest is generated (Renderer::appendCity).
  CityChunkSink on_building_chunk;
};

LoadedCity loadCity(const std::filesystem::path& osm, std::optional<GeoPoint> origin,
                    Diagnostics& diagnostics, const CityOptions& options = {});

// The local rectangle holding the city's buildings and streets; a 1 m square about the origin
// when there are none.
LocalBounds cityExtent(const OsmImportResult& import);

// One line: estimated heights and inferred roofs; a second: terrain and ground timings.
std::string generationSummary(const LoadedCity& city);

// The city's trees and street furniture to the renderer, in one setInstances call.
void uploadInstances(Renderer& renderer, const LoadedCity& city);

}  // namespace polis
