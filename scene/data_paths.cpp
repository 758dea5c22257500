#include "scene/data_paths.hpp"

#include <cstdlib>
#include <string>

namespace polis {

namespace fs = std::filesystem;

DataLookup findDataFile(const fs::path& name, const fs::path& scene_dir) {
  DataLookup lookup;
  auto tryPath = [&](const fs::path& p) {
    lookup.tried.push_back(p);
    std::error_code ec;
    if (!lookup.found && fs::is_regular_file(p, ec)) lookup.found = p;
  };
  if (name.is_absolute()) {
    tryPath(name);
    return lookup;
  }
  if (const char* env = std::getenv("POLIS_DATA"); env && *env) tryPath(fs::path(env) / name);
  tryPath(fs::path("data") / name);
  tryPath(fs::path("..") / "shared" / "data" / name);
  if (!scene_dir.empty()) {
    // A scene in <repo>/scenes/ finds <repo>/data and the shared data folder beside the repo,
    // so `polis render` works from any working directory.
    tryPath(scene_dir / name);
    tryPath(scene_dir / ".." / "data" / name);
    tryPath(scene_dir / ".." / ".." / "shared" / "data" / name);
  }
#ifdef POLIS_SOURCE_DIR
  // Files the repository carries (assets/...) are found whatever the working directory.
  tryPath(fs::path(POLIS_SOURCE_DIR) / name);
  tryPath(fs::path(POLIS_SOURCE_DIR) / ".." / "shared" / "data" / name);
#endif
  if (lookup.found) lookup.found = fs::weakly_canonical(*lookup.found);
  return lookup;
}

std::string missingDataMessage(const fs::path& name, const DataLookup& lookup) {
  std::string msg = "error: data file '" + name.string() + "' not found; tried:\n";
  for (const auto& p : lookup.tried) msg += "  " + p.string() + "\n";
  msg +=
      "Set POLIS_DATA to the folder holding it, or pass --osm FILE. OSM extracts (.osm.pbf) of any "
      "region can be downloaded from an OSM extract service or cut from a planet file with "
      "`osmium extract -b LON1,LAT1,LON2,LAT2 planet.osm.pbf -o city.osm.pbf`.\n";
  return msg;
}

}  // namespace polis
