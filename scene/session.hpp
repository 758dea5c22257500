#pragma once
// What render and bench share: the scene resolved, the city loaded, cameras resolved.
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "scene/city_loader.hpp"
#include "scene/source.hpp"
#include "scene/scene_file.hpp"
#include "engine/renderer.hpp"
#include "importers/local_frame.hpp"

namespace polis {

struct Session {
  Scene scene;
  std::filesystem::path osm_file;
  LoadedCity city;
  std::unique_ptr<LocalFrame> frame;
  Diagnostics diagnostics;
};

// Loads scene + city. On failure prints the reason and returns nullptr with exit_code set.
// `on_building_chunk`, when set, receives the buildings in pieces while they are generated.
// `tiles`, when its on_piece is set and args.tile_size_m > 0, receives the city tile by tile
// while the file is still read (tile_streamer.hpp), and on_building_chunk nothing.
// `filter` limits the tiles made (a bake's shard); the session's city.mesh then holds only
// theirs and the also_build buildings.
struct CityTileSinks {
  TiledCity::PieceSink on_piece;
  TiledCity::PieceRemover on_removed;
  TileFilter filter;
};
std::unique_ptr<Session> openSession(const SourceArgs& args, int& exit_code,
                                     const CityChunkSink& on_building_chunk = {},
                                     const CityTileSinks& tiles = {});

// Uploads the city's buildings, terrain and ground layers.
void uploadCity(Renderer& renderer, const LoadedCity& city);

// geo.alt_m is taken above `terrain`'s surface under the camera (nullptr: above z = 0).
Camera toLocalCamera(const GeoCamera& geo, const LocalFrame& frame,
                     const Terrain* terrain = nullptr);
// A bird's-eye view that fits the whole city, for scenes without named views; heights above
// the terrain under the city's centre.
Camera overviewCamera(const CityMesh& mesh, const Terrain* terrain = nullptr);

// The camera the arguments ask for: --camera, else --view, else the scene's default view,
// else the overview. Returns std::nullopt (and prints why) for an unknown view name.
std::optional<Camera> resolveCamera(const SourceArgs& args, const Session& session,
                                    std::string* view_name = nullptr);

}  // namespace polis
