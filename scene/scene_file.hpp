#pragma once
// Scene files (TOML): data sources, origin, named camera views, default render settings.
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "importers/local_frame.hpp"

namespace polis {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A camera given geographically. alt_m is metres above the ground under the camera: the
// terrain surface where the scene has DEMs (so a view keeps its height over the streets
// below whatever the relief), else flat ground at the origin's level.
struct GeoCamera {
  double lat_deg = 0, lon_deg = 0, alt_m = 0;
  double heading_deg = 0;  // compass, 0 = north
  double pitch_deg = -30;  // above horizon
  double fov_deg = 60;     // vertical
};

// [traffic]: the scene's living city (scene/traffic_view.hpp). Unset fields keep the defaults;
// the command line overrides them.
struct SceneTraffic {
  bool enabled = false;           // polis render draws traffic without --traffic
  std::optional<unsigned> seed;   // of the demand and the simulation
  std::optional<double> density;  // cars departing per hour per km of lane, the day's mean
  std::optional<double> bicycles; // bicycles per car
  std::filesystem::path counts;   // counts by OSM way (CSV), resolved like the data files
  std::string live;               // http(s) URL of live counts (JSON), tried before `counts`
};

struct Scene {
  std::string name;
  std::filesystem::path file;  // scene file, empty for ad-hoc scenes
  std::optional<GeoPoint> origin;
  std::filesystem::path osm;  // as written; resolve with findDataFile
  // DEM files as written, resolved like osm; empty: flat ground by choice (no notice).
  std::vector<std::filesystem::path> dem;
  std::map<std::string, GeoCamera> views;
  std::string default_view;
  std::optional<SceneTraffic> traffic;
};

// Throws SceneError with "file:line:col: message" for malformed files.
Scene loadScene(const std::filesystem::path& file);

// The view called `name`; throws SceneError naming the scene's views when it has none of that name.
const GeoCamera& findView(const Scene& scene, const std::string& name);

// "LAT,LON,ALT_M,HEADING_DEG,PITCH_DEG,FOV_DEG"; throws SceneError when malformed.
GeoCamera parseCameraSpec(const std::string& spec);

// <repo>/scenes/aachen.toml, located relative to the working directory or the source tree.
std::filesystem::path defaultScenePath();

}  // namespace polis
