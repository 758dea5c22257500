#pragma once
// OSM file (+ DEMs) -> records -> terrain, ground layers and city mesh, with timings, a
// progress line and the import summary.
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "scene/memory_usage.hpp"
#include "city/city_builder.hpp"
#include "city/city_mesh.hpp"
#include "city/city_tiles.hpp"
#include "city/ground_layers.hpp"
#include "city/height_estimator.hpp"
#include "city/roof_inference.hpp"
#include "city/terrain.hpp"
#include "city/vegetation.hpp"
#include "scene/city_lights.hpp"
#include "scene/furniture_models.hpp"
#include "scene/tree_models.hpp"
#include "city/street_furniture.hpp"
#include "importers/dem_reader.hpp"
#include "importers/diagnostics.hpp"
#include "importers/osm_import.hpp"

namespace polis {

// Terrain reaches this far beyond the city's buildings and streets: far enough that views
// from outside the city (Monaco's from the sea) stand over terrain and its edge lies in haze.
inline constexpr double kTerrainMarginM = 3000;

// What a tiled load did when (scene/tile_streamer.hpp), for --timings and the tests.
struct TileStreamEvent {
  enum class Kind : uint8_t {
    TileHandedOver,   // parser thread: a tile's batch left for generation
    WaySectionEnded,  // parser thread: the last building batch came, partial tiles follow
    ParseFinished,    // parser thread: the import returned
    TileUploaded,     // generation thread: the batch's piece was handed to the renderer
    TilesFixed,       // generation thread: fix-ups done
  };
  Kind kind = Kind::TileHandedOver;
  uint64_t key = 0;  // tilePieceKey for tile events
  double at_s = 0;   // since the load began
};

struct StreamTimings {
  bool tiled = false;
  double tile_size_m = 0;
  // Seconds since the load began; -1: never happened.
  double first_tile_handed_s = -1;    // a tile left the parser for generation
  double first_tile_uploaded_s = -1;  // its piece was staged for the GPU: drawable from here
  double parse_finished_s = -1;
  double all_done_s = -1;  // fix-ups done, every tile final
  std::size_t batches = 0;  // tile pieces generated while the file was read
  TileFixUpStats fixup;
  SkippedTiles skipped;  // what the tiles outside options.tile_filter would hold
  std::vector<TileStreamEvent> events;  // in the order they happened
};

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
  FurnitureStyles furniture_styles = defaultFurnitureStyles();  // as placed (catalogue's)
  LightSet lights;  // street lamps, shop fronts, signs (scene/city_lights.hpp)
  CityLightStats light_stats;
  double furniture_seconds = 0;  // catalogue, placement and model loading
  double geometry_seconds = 0;  // buildings: heights, roofs, meshes
  double heights_seconds = 0;   // of which: heights estimated from neighbours
  double roofs_seconds = 0;     //           roof shapes inferred
  double buildings_seconds = 0; //           bases and meshes (tiled: the fix-up)
  double terrain_seconds = 0;   // DEM reading, terrain grid and chunks
  double ground_seconds = 0;    // ground layers, fitted to the terrain (beside the buildings)
  double generation_seconds = 0;  // all of it, wall clock after the import
  StreamTimings streaming;
  std::vector<RssSample> memory;  // host memory at the end of each stage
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
  // Receives building geometry in pieces while the rest is generated (appendCity).
  CityChunkSink on_building_chunk;
  // Tiled load (scene/tile_streamer.hpp) when > 0 and on_tile_piece is set: the parse runs on a
  // worker thread and tiles are generated and handed over while it reads the file.
  double tile_size_m = 0;
  std::size_t tile_flush_buildings = kDefaultTileFlushBuildings;
  TiledCity::PieceSink on_tile_piece;       // setCityPiece (scene/city_inputs.hpp)
  TiledCity::PieceRemover on_tile_removed;  // Renderer::removeBuildingsPiece
  TileFilter tile_filter;  // tiled load only: the tiles made (city.mesh holds only those)
};

// The stages after the parse, one sequence for loadCity and the tiled load: the terrain, then
// the building records finished (heights, roofs) and the buildings made by `make_buildings`
// (the whole mesh, or the tiles' fix-up), beside the ground layers, trees and furniture on
// their own threads. Sets the stage timings and memory samples.
void runCityStages(LoadedCity& city, const CityOptions& options, Diagnostics& diagnostics,
                   const std::function<void(LoadedCity&)>& make_buildings);
// The terrain extent for a city within `city_bounds`: kTerrainMarginM more, whole chunks.
LocalBounds terrainExtentFor(const LocalBounds& city_bounds, const TerrainOptions& options);

LoadedCity loadCity(const std::filesystem::path& osm, std::optional<GeoPoint> origin,
                    Diagnostics& diagnostics, const CityOptions& options = {});

// The local rectangle holding the city's buildings and streets; a 1 m square about the origin
// when there are none.
LocalBounds cityExtent(const OsmImportResult& import);

// One line: estimated heights and inferred roofs; a second: terrain and ground timings.
std::string generationSummary(const LoadedCity& city);

// The city's trees and street furniture to the renderer, in one InstancesModule::set call.
void uploadInstances(Renderer& renderer, const LoadedCity& city);

}  // namespace polis
