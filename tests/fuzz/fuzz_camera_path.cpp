// Camera paths (polis fly --path): a path of valid poses, or CameraPathError naming the place.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "apps/fly/camera_path.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const polis::CameraPath path = polis::parseCameraPath(text, "fuzz.json");
    for (const polis::CameraPose& pose : path.poses)
      if (!std::isfinite(pose.camera.position.x) || !std::isfinite(pose.camera.heading_deg) ||
          !std::isfinite(pose.camera.fov_deg))
        std::abort();  // accepted a pose no frame can be rendered from
    if (!path.poses.empty()) (void)path.cameraAt(path.poses.size() + 3);
    // What was accepted writes back and reads again to the same poses.
    const polis::CameraPath again = polis::parseCameraPath(polis::cameraPathJson(path), "again");
    if (again.poses.size() != path.poses.size()) std::abort();
  } catch (const polis::CameraPathError&) {
  }
  return 0;
}
