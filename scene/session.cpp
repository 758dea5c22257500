#include "scene/session.hpp"
#include "scene/city_inputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/trigonometric.hpp>

#include "scene/data_paths.hpp"

namespace polis {

std::unique_ptr<Session> openSession(const SourceArgs& args, int& exit_code,
                                     const CityChunkSink& on_building_chunk,
                                     const CityTileSinks& tiles) {
  auto session = std::make_unique<Session>();
  try {
    if (!args.osm.empty()) {
      session->scene.name = std::filesystem::path(args.osm).stem().string();
      // A file named on the command line is first the one the user sees beside them; the data
      // folders are searched only when there is none.
      std::error_code ec;
      session->scene.osm = std::filesystem::is_regular_file(args.osm, ec)
                               ? std::filesystem::weakly_canonical(args.osm, ec)
                               : std::filesystem::path(args.osm);
      if (!args.scene.empty()) {
        // --osm with --scene: the scene's origin, DEMs and views over another extract.
        Scene s = loadScene(args.scene);
        session->scene.origin = s.origin;
        session->scene.dem = s.dem;
        session->scene.views = s.views;
        session->scene.default_view = s.default_view;
      }
    } else {
      session->scene = loadScene(args.scene.empty() ? defaultScenePath() : std::filesystem::path(args.scene));
    }
    // What the command will ask for after the import, checked before it (an import takes
    // seconds): the camera's values and the view's name.
    if (!args.camera.empty()) parseCameraSpec(args.camera);
    if (args.camera.empty() && !args.view.empty()) findView(session->scene, args.view);
  } catch (const SceneError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    exit_code = kExitUnusable;
    return nullptr;
  }

  const auto scene_dir = session->scene.file.empty() ? std::filesystem::path()
                                                     : session->scene.file.parent_path();
  DataLookup lookup = findDataFile(session->scene.osm, scene_dir);
  if (!lookup.found) {
    std::fputs(missingDataMessage(session->scene.osm, lookup).c_str(), stderr);
    exit_code = kExitUnusable;
    return nullptr;
  }
  session->osm_file = *lookup.found;

  CityOptions city_options;
  city_options.infer_roofs = !args.no_roof_inference;
  city_options.ground_layers = !args.buildings_only;
  city_options.trees = !args.buildings_only;
  city_options.furniture = !args.buildings_only;
  city_options.scene_dir = scene_dir;
  city_options.on_building_chunk = on_building_chunk;
  city_options.tile_size_m = args.tile_size_m;
  city_options.on_tile_piece = tiles.on_piece;
  city_options.on_tile_removed = tiles.on_removed;
  city_options.tile_filter = tiles.filter;
  for (const auto& dem : session->scene.dem) {
    DataLookup dem_lookup = findDataFile(dem, scene_dir);
    // A missing DEM is not fatal: the mosaic reports it ("dem-missing") and the scene gets
    // flat ground where nothing else covers it.
    city_options.dem_files.push_back(dem_lookup.found ? *dem_lookup.found : dem);
  }
  try {
    session->city =
        loadCity(session->osm_file, session->scene.origin, session->diagnostics, city_options);
  } catch (const OsmImportError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    exit_code = kExitUnusable;
    return nullptr;
  }
  session->frame = std::make_unique<LocalFrame>(session->city.import.origin);
  buildCityLights(session->city, session->osm_file.filename().string(), session->diagnostics);
  // A filtered load counts the unmade tiles' buildings too: a shard without tiles of its own
  // is still a shard of a city that has some.
  if (session->city.mesh.buildings.empty() && session->city.streaming.skipped.with_geometry.empty()) {
    session->diagnostics.print(stderr);
    std::fprintf(stderr, "error: %s: no building could be built; nothing to render\n",
                 session->osm_file.string().c_str());
    exit_code = kExitUnusable;
    return nullptr;
  }
  exit_code = kExitOk;
  return session;
}

void uploadCity(Renderer& renderer, const LoadedCity& city) {
  setCity(renderer, city.mesh);
  setCityGround(renderer, city.terrain_chunks, &city.ground);
  uploadInstances(renderer, city);
}

Camera toLocalCamera(const GeoCamera& geo, const LocalFrame& frame, const Terrain* terrain) {
  Camera c;
  const glm::dvec2 xy = frame.toLocal2d(geo.lat_deg, geo.lon_deg);
  const double ground = terrain ? terrain->surfaceHeightAt(xy.x, xy.y) : 0.0;
  c.position = {xy.x, xy.y, ground + geo.alt_m};
  c.heading_deg = geo.heading_deg;
  c.pitch_deg = geo.pitch_deg;
  c.fov_deg = geo.fov_deg;
  return c;
}

Camera overviewCamera(const CityMesh& mesh, const Terrain* terrain) {
  const glm::dvec3 lo = mesh.bounds_min, hi = mesh.bounds_max;
  const glm::dvec3 centre = (lo + hi) * 0.5;
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, 50.0});
  Camera c;
  c.pitch_deg = -40;
  c.fov_deg = 50;
  c.heading_deg = 0;
  // Far enough south and up that the extent fits the vertical field of view.
  const double distance = 0.5 * extent / std::tan(glm::radians(c.fov_deg * 0.5)) + 0.5 * extent;
  const double pitch = glm::radians(-c.pitch_deg);
  // Heights from the ground under the city's centre, which the view looks at.
  const double ground = terrain ? terrain->surfaceHeightAt(centre.x, centre.y) : 0.0;
  c.position = {centre.x, centre.y - distance * std::cos(pitch),
                ground + distance * std::sin(pitch)};
  return c;
}

std::optional<Camera> resolveCamera(const SourceArgs& args, const Session& session,
                                    std::string* view_name) {
  auto name = [&](const std::string& n) {
    if (view_name) *view_name = n;
  };
  if (!args.camera.empty()) {
    try {
      name("camera");
      return toLocalCamera(parseCameraSpec(args.camera), *session.frame,
                           session.city.terrain.get());
    } catch (const SceneError& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return std::nullopt;
    }
  }
  const std::string wanted = args.view.empty() ? session.scene.default_view : args.view;
  if (!wanted.empty()) {
    try {
      const GeoCamera& view = findView(session.scene, wanted);
      name(wanted);
      return toLocalCamera(view, *session.frame, session.city.terrain.get());
    } catch (const SceneError& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return std::nullopt;
    }
  }
  name("overview");
  return overviewCamera(session.city.mesh, session.city.terrain.get());
}

}  // namespace polis
