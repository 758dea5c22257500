#pragma once
// A baked city (`polis bake`) onto a renderer, the counterpart of loadCityOnGpu for
// `--tiles DIR`: the manifests are read and unioned, the base file (terrain, ground layers,
// trees, furniture, lights) is uploaded at once, the facade grammars are set up as for a
// generated city, and the building tiles are left to a TileLoader that the frame loop drives
// by distance from the camera under a GPU memory budget.
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "scene/gpu_city.hpp"
#include "scene/tile_loader.hpp"

namespace polis {

struct BakedCity {
  std::unique_ptr<Session> session;  // scene views, local frame, base content; no buildings
  TileManifest manifest;             // every shard's, unioned
  std::unique_ptr<TileLoader> loader;
};

// Tile loader options from the command line: MiB budgets and the repeat count.
TileLoaderOptions tileLoaderOptions(const SourceArgs& source);

// Loads source.tiles. On an unusable manifest prints why and returns nullptr with exit_code
// kExitUnusable; a bad base file is a "bad-tile" warning (the buildings still load).
std::unique_ptr<BakedCity> loadBakedCityOnGpu(Renderer& renderer, const SourceArgs& source,
                                              const GpuCityOptions& options, int& exit_code);

// Height of the baked terrain's surface at (x, y), as Terrain::surfaceHeightAt draws it
// (points beyond the chunks take their nearest edge); 0 without terrain chunks.
double bakedGroundHeight(std::span<const TerrainChunk> chunks, double x_m, double y_m);

// resolveCamera for a baked city's session: heights above its baked terrain.
std::optional<Camera> resolveBakedCamera(const SourceArgs& args, const Session& session,
                                         const TileManifest& manifest,
                                         std::string* view_name = nullptr);

// One line: tiles resident of all, buildings, GPU bytes against the budget, bad files.
std::string tileLoaderSummary(const TileLoaderStats& stats, const TileLoaderOptions& options);

}  // namespace polis
