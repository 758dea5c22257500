#include "apps/fly/camera_path.hpp"
#include "support/atomic_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace polis {
namespace {

constexpr const char* kFormat = "polis-camera-path";
constexpr int kVersion = 1;

// nlohmann reports a byte offset; messages elsewhere give line:column.
std::string lineColumn(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

double finiteNumber(const nlohmann::json& pose, const char* key, const std::string& where) {
  const auto it = pose.find(key);
  if (it == pose.end() || !it->is_number())
    throw CameraPathError(where + "." + key + ": missing or not a number");
  const double value = it->get<double>();
  if (!std::isfinite(value)) throw CameraPathError(where + "." + key + ": not finite");
  return value;
}

}  // namespace

const Camera& CameraPath::cameraAt(std::size_t frame) const {
  return poses[std::min(frame, poses.size() - 1)].camera;
}

std::string cameraPathJson(const CameraPath& path) {
  nlohmann::json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["scene"] = path.scene;
  nlohmann::json poses = nlohmann::json::array();
  for (std::size_t k = 0; k < path.poses.size(); ++k) {
    const CameraPose& p = path.poses[k];
    const Camera& c = p.camera;
    poses.push_back({{"frame", k},
                     {"time_s", p.time_s},
                     {"position_m", {c.position.x, c.position.y, c.position.z}},
                     {"heading_deg", c.heading_deg},
                     {"pitch_deg", c.pitch_deg},
                     {"fov_deg", c.fov_deg}});
  }
  j["poses"] = std::move(poses);
  // nlohmann writes doubles with the shortest text that reads back to the same value.
  return j.dump(1) + "\n";
}

namespace {

CameraPath parseCameraPathJson(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is one past the offending character.
    throw CameraPathError(source + ":" + lineColumn(text, e.byte ? e.byte - 1 : 0) +
                          ": not JSON: " + e.what());
  }
  if (!j.is_object() || j.value("format", std::string()) != kFormat)
    throw CameraPathError(source + ": not a camera path (\"format\": \"" + kFormat + "\" missing)");
  if (!j.contains("version") || !j["version"].is_number_integer() ||
      j["version"].get<int>() != kVersion)
    throw CameraPathError(source + ": unsupported version (this polis reads version " +
                          std::to_string(kVersion) + ")");
  CameraPath path;
  if (j.contains("scene") && j["scene"].is_string()) path.scene = j["scene"].get<std::string>();
  const auto poses = j.find("poses");
  if (poses == j.end() || !poses->is_array() || poses->empty())
    throw CameraPathError(source + ": \"poses\" missing or empty");
  for (std::size_t k = 0; k < poses->size(); ++k) {
    const nlohmann::json& pose = (*poses)[k];
    const std::string where = source + ": poses[" + std::to_string(k) + "]";
    if (!pose.is_object()) throw CameraPathError(where + ": not an object");
    const double frame = finiteNumber(pose, "frame", where);
    if (frame != double(k))
      throw CameraPathError(where + ".frame: is " + pose["frame"].dump() + ", expected " +
                            std::to_string(k) + " (frames rise by one from 0)");
    const auto position = pose.find("position_m");
    if (position == pose.end() || !position->is_array() || position->size() != 3)
      throw CameraPathError(where + ".position_m: expected [x, y, z] in metres");
    CameraPose p;
    for (int axis = 0; axis < 3; ++axis) {
      const nlohmann::json& v = (*position)[axis];
      if (!v.is_number() || !std::isfinite(v.get<double>()))
        throw CameraPathError(where + ".position_m[" + std::to_string(axis) +
                              "]: not a finite number");
      p.camera.position[axis] = v.get<double>();
    }
    p.time_s = finiteNumber(pose, "time_s", where);
    p.camera.heading_deg = finiteNumber(pose, "heading_deg", where);
    p.camera.pitch_deg = finiteNumber(pose, "pitch_deg", where);
    if (p.camera.pitch_deg < -90 || p.camera.pitch_deg > 90)
      throw CameraPathError(where + ".pitch_deg: outside [-90, 90]");
    p.camera.fov_deg = finiteNumber(pose, "fov_deg", where);
    if (p.camera.fov_deg <= 1 || p.camera.fov_deg >= 179)
      throw CameraPathError(where + ".fov_deg: outside (1, 179)");
    path.poses.push_back(p);
  }
  return path;
}

}  // namespace

CameraPath parseCameraPath(const std::string& text, const std::string& source) {
  // Whatever else the JSON library refuses (a number too large for a double, a key of the
  // wrong type) is the file's fault too: named, never an uncaught exception.
  try {
    return parseCameraPathJson(text, source);
  } catch (const nlohmann::json::exception& e) {
    throw CameraPathError(source + ": not a valid camera path: " + e.what());
  }
}

CameraPath loadCameraPath(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CameraPathError(file.string() + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return parseCameraPath(text.str(), file.string());
}

void saveCameraPath(const std::filesystem::path& file, const CameraPath& path) {
  if (const std::string error = writeFileAtomically(file, cameraPathJson(path)); !error.empty())
    throw CameraPathError(error);
}

}  // namespace polis
