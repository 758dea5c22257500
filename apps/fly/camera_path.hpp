#pragma once
// Camera paths: what `polis fly` records (key R) and plays back (--path), one pose per frame.
// Playback is indexed by frame number, never by clock time, so a path gives the same frames on
// any machine at any speed. JSON format (docs/fly.md):
//
//   { "format": "polis-camera-path", "version": 1,
//     "scene": "scenes/aachen.toml",            // informative: the scene it was recorded in
//     "poses": [ { "frame": 0, "time_s": 0.0,   // frame index, seconds since recording began
//                  "position_m": [x, y, z],     // local ENU metres of the scene's origin
//                  "heading_deg": 90, "pitch_deg": -20, "fov_deg": 60 }, ... ] }
//
// "frame" must rise by exactly one from 0; time_s is what the recording clock said (for
// replaying at recorded speed later; playback ignores it).
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/renderer.hpp"

namespace polis {

class CameraPathError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CameraPose {
  double time_s = 0;
  Camera camera;  // position, heading_deg, pitch_deg, fov_deg (near_m is not stored)
};

struct CameraPath {
  std::string scene;
  std::vector<CameraPose> poses;  // poses[k] is frame k

  // The pose of frame k: the last pose once the path has ended. Precondition: !poses.empty().
  const Camera& cameraAt(std::size_t frame) const;
};

// JSON text for `path` (doubles written so that they read back bit for bit).
std::string cameraPathJson(const CameraPath& path);
// Parses JSON text; `source` names it in messages. Throws CameraPathError with
// "source:line:col: ..." for malformed JSON and "source: poses[i].field: ..." for a bad pose.
CameraPath parseCameraPath(const std::string& text, const std::string& source);

// File forms of the two above; failures to open or write throw CameraPathError naming the file.
CameraPath loadCameraPath(const std::filesystem::path& file);
void saveCameraPath(const std::filesystem::path& file, const CameraPath& path);

}  // namespace polis
