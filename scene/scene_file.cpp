#include "scene/scene_file.hpp"

#include <cmath>
#include <sstream>

#include <toml++/toml.h>

namespace polis {

namespace fs = std::filesystem;

namespace {

double requireNumber(const toml::table& t, std::string_view key, const std::string& ctx) {
  auto v = t[key].value<double>();
  if (!v) {
    std::ostringstream msg;
    msg << ctx << ": missing or non-numeric '" << key << "'";
    if (auto src = t.source(); src.begin) msg << " (at line " << src.begin.line << ")";
    throw SceneError(msg.str());
  }
  return *v;
}

// Each value finite and in its range, or a SceneError naming `who`'s field and the range.
void checkCamera(const GeoCamera& c, const std::string& who) {
  const auto check = [&](double v, const char* field, double lo, double hi, bool open) {
    const bool inside = open ? v > lo && v < hi : v >= lo && v <= hi;
    if (std::isfinite(v) && inside) return;
    std::ostringstream msg;
    msg << who << ": " << field << " = " << v << " is outside " << (open ? "(" : "[") << lo << ", "
        << hi << (open ? ")" : "]");
    throw SceneError(msg.str());
  };
  check(c.lat_deg, "latitude", -90, 90, false);
  check(c.lon_deg, "longitude", -180, 180, false);
  // Metres above the ground: a little below it (a cellar, a tunnel) up to a high aircraft.
  check(c.alt_m, "altitude", -100, 100000, false);
  check(c.heading_deg, "heading", -3600, 3600, false);
  check(c.pitch_deg, "pitch", -90, 90, false);
  check(c.fov_deg, "field of view", 1, 170, true);
}

SceneTraffic parseTraffic(const toml::table& t, const std::string& ctx) {
  SceneTraffic traffic;
  auto fail = [&](std::string_view key, const std::string& what) {
    std::ostringstream msg;
    msg << ctx << ": " << key << " " << what;
    if (auto src = t[key].node() ? t[key].node()->source() : t.source(); src.begin)
      msg << " (at line " << src.begin.line << ")";
    throw SceneError(msg.str());
  };
  for (const auto& [key, node] : t) {
    const std::string_view k = key.str();
    if (k == "enabled") {
      if (!node.is_boolean()) fail(k, "must be true or false");
      traffic.enabled = *node.value<bool>();
    } else if (k == "seed") {
      const auto v = node.value<int64_t>();
      if (!node.is_integer() || !v || *v < 0 || *v > 4294967295) fail(k, "must be an integer 0-4294967295");
      traffic.seed = unsigned(*v);
    } else if (k == "density" || k == "bicycles") {
      const auto v = node.value<double>();
      const double hi = k == "density" ? 10000.0 : 5.0;
      if (!v || !std::isfinite(*v) || *v < (k == "density" ? 0.01 : 0.0) || *v > hi)
        fail(k, "must be a number up to " + std::to_string(int(hi)));
      (k == "density" ? traffic.density : traffic.bicycles) = *v;
    } else if (k == "counts") {
      const auto v = node.value<std::string>();
      if (!v || v->empty()) fail(k, "must name a counts file (CSV by OSM way)");
      traffic.counts = *v;
    } else if (k == "live") {
      const auto v = node.value<std::string>();
      if (!v || (v->rfind("http://", 0) != 0 && v->rfind("https://", 0) != 0))
        fail(k, "must be an http:// or https:// URL");
      traffic.live = *v;
    } else {
      fail(k, "is not a traffic setting (enabled, seed, density, bicycles, counts, live)");
    }
  }
  return traffic;
}

GeoCamera parseView(const toml::table& t, const std::string& ctx) {
  GeoCamera c;
  c.lat_deg = requireNumber(t, "lat", ctx);
  c.lon_deg = requireNumber(t, "lon", ctx);
  c.alt_m = requireNumber(t, "alt_m", ctx);
  c.heading_deg = t["heading_deg"].value_or(0.0);
  c.pitch_deg = t["pitch_deg"].value_or(-30.0);
  c.fov_deg = t["fov_deg"].value_or(60.0);
  checkCamera(c, ctx);
  return c;
}

}  // namespace

Scene loadScene(const fs::path& file) {
  std::error_code ec;
  if (fs::is_directory(file, ec))
    throw SceneError(file.string() + ": is a directory, not a scene file (a .toml, e.g. scenes/aachen.toml)");
  if (!fs::exists(file, ec)) throw SceneError(file.string() + ": no such scene file");
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << file.string() << ":" << e.source().begin.line << ":" << e.source().begin.column << ": "
        << e.description();
    throw SceneError(msg.str());
  }
  Scene scene;
  scene.file = file;
  scene.name = root["name"].value_or(file.stem().string());
  if (auto origin = root["origin"].as_table()) {
    GeoPoint p;
    p.lat_deg = requireNumber(*origin, "lat", file.string() + " [origin]");
    p.lon_deg = requireNumber(*origin, "lon", file.string() + " [origin]");
    scene.origin = p;
  }
  if (auto data = root["data"].as_table()) {
    scene.osm = (*data)["osm"].value_or(std::string());
    if (auto dem = (*data)["dem"].as_array())
      for (const auto& d : *dem)
        if (auto s = d.value<std::string>()) scene.dem.emplace_back(*s);
  }
  if (scene.osm.empty()) throw SceneError(file.string() + ": [data] osm = \"FILE\" is required");
  if (auto views = root["views"].as_table()) {
    for (const auto& [name, node] : *views) {
      auto t = node.as_table();
      if (!t) throw SceneError(file.string() + ": views." + std::string(name.str()) + " must be a table");
      scene.views[std::string(name.str())] =
          parseView(*t, file.string() + " [views." + std::string(name.str()) + "]");
    }
  }
  if (auto node = root["traffic"]; node) {
    auto t = node.as_table();
    if (!t) throw SceneError(file.string() + ": traffic must be a table ([traffic])");
    scene.traffic = parseTraffic(*t, file.string() + " [traffic]");
  }
  scene.default_view = root["default_view"].value_or(std::string());
  if (scene.default_view.empty() && !scene.views.empty()) scene.default_view = scene.views.begin()->first;
  return scene;
}

const GeoCamera& findView(const Scene& scene, const std::string& name) {
  const auto it = scene.views.find(name);
  if (it != scene.views.end()) return it->second;
  std::string known;
  for (const auto& [n, v] : scene.views) known += " " + n;
  throw SceneError("scene '" + scene.name + "' has no view '" + name +
                   "'; views:" + (known.empty() ? " (none)" : known));
}

GeoCamera parseCameraSpec(const std::string& spec) {
  std::vector<double> v;
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw SceneError("--camera: '" + item + "' is not a number");
    }
  }
  if (v.size() != 6)
    throw SceneError("--camera expects LAT,LON,ALT_M,HEADING_DEG,PITCH_DEG,FOV_DEG (6 numbers), got " +
                     std::to_string(v.size()));
  GeoCamera c{v[0], v[1], v[2], v[3], v[4], v[5]};
  checkCamera(c, "--camera");
  return c;
}

fs::path defaultScenePath() {
  const fs::path rel = fs::path("scenes") / "aachen.toml";
  std::error_code ec;
  if (fs::is_regular_file(rel, ec)) return rel;
#ifdef POLIS_SOURCE_DIR
  return fs::path(POLIS_SOURCE_DIR) / rel;
#else
  return rel;
#endif
}

}  // namespace polis
