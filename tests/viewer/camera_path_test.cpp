// Camera path JSON: exact round trip, frame-indexed playback, messages for bad files.
#include "apps/fly/camera_path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

namespace polis {
namespace {

CameraPath samplePath() {
  CameraPath path;
  path.scene = "tests/data/scenes/block.toml";
  for (int k = 0; k < 5; ++k) {
    CameraPose pose;
    pose.time_s = k / 60.0;
    // Values with no short decimal form: the text must still read back bit for bit.
    pose.camera.position = {12.345678901234567 + k / 3.0, -7.1 * k + 1e-9,
                            1.7 + std::sqrt(2.0) * k};
    pose.camera.heading_deg = std::fmod(359.9 + k * 0.1, 360.0);
    pose.camera.pitch_deg = -89.99 + k;
    pose.camera.fov_deg = 55 + k / 7.0;
    path.poses.push_back(pose);
  }
  return path;
}

TEST(CameraPath, JsonRoundTripIsExact) {
  const CameraPath path = samplePath();
  const CameraPath back = parseCameraPath(cameraPathJson(path), "memory");
  EXPECT_EQ(back.scene, path.scene);
  ASSERT_EQ(back.poses.size(), path.poses.size());
  for (std::size_t k = 0; k < path.poses.size(); ++k) {
    const Camera& a = path.poses[k].camera;
    const Camera& b = back.poses[k].camera;
    EXPECT_EQ(a.position, b.position) << k;
    EXPECT_EQ(a.heading_deg, b.heading_deg) << k;
    EXPECT_EQ(a.pitch_deg, b.pitch_deg) << k;
    EXPECT_EQ(a.fov_deg, b.fov_deg) << k;
    EXPECT_EQ(path.poses[k].time_s, back.poses[k].time_s) << k;
  }
  // And text -> path -> text is stable.
  EXPECT_EQ(cameraPathJson(back), cameraPathJson(path));
}

TEST(CameraPath, FileRoundTrip) {
  const auto file = std::filesystem::temp_directory_path() / "polis_camera_path_test" / "p.json";
  std::filesystem::remove_all(file.parent_path());
  saveCameraPath(file, samplePath());  // creates the folder
  const CameraPath back = loadCameraPath(file);
  EXPECT_EQ(back.poses.size(), 5u);
  EXPECT_EQ(back.poses[3].camera.position, samplePath().poses[3].camera.position);
}

TEST(CameraPath, PlaybackIsIndexedByFrameAndHoldsTheLastPose) {
  const CameraPath path = samplePath();
  for (std::size_t k = 0; k < 5; ++k)
    EXPECT_EQ(path.cameraAt(k).position, path.poses[k].camera.position);
  EXPECT_EQ(path.cameraAt(5).position, path.poses[4].camera.position);
  EXPECT_EQ(path.cameraAt(1000).heading_deg, path.poses[4].camera.heading_deg);
}

std::string errorOf(const std::string& text) {
  try {
    parseCameraPath(text, "p.json");
  } catch (const CameraPathError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(CameraPath, MalformedJsonNamesLineAndColumn) {
  const std::string message =
      errorOf("{\n  \"format\": \"polis-camera-path\",\n  \"version\": 1,\n  oops\n}");
  EXPECT_NE(message.find("p.json:4:"), std::string::npos) << message;
}

TEST(CameraPath, BadPosesNameTheElement) {
  std::string text = cameraPathJson(samplePath());
  // Second pose without a heading.
  const std::size_t second = text.find("\"frame\": 1");
  const std::size_t heading = text.find("\"heading_deg\"", second);
  text.replace(heading, 13, "\"headingdeg\"");
  EXPECT_NE(errorOf(text).find("poses[1].heading_deg: missing"), std::string::npos)
      << errorOf(text);

  std::string skipped = cameraPathJson(samplePath());
  skipped.replace(skipped.find("\"frame\": 2"), 10, "\"frame\": 7");
  EXPECT_NE(errorOf(skipped).find("poses[2].frame"), std::string::npos) << errorOf(skipped);

  EXPECT_NE(errorOf(R"({"format": "polis-camera-path", "version": 1, "poses": []})").find("empty"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"format": "other", "version": 1})").find("not a camera path"),
            std::string::npos);
  EXPECT_NE(
      errorOf(R"({"format": "polis-camera-path", "version": 2, "poses": []})").find("version"),
      std::string::npos);
  const std::string pose =
      R"({"format": "polis-camera-path", "version": 1, "poses": [{"frame": 0, "time_s": 0,
          "position_m": [0, 0], "heading_deg": 0, "pitch_deg": 0, "fov_deg": 60}]})";
  EXPECT_NE(errorOf(pose).find("poses[0].position_m"), std::string::npos) << errorOf(pose);
  const std::string pitch =
      R"({"format": "polis-camera-path", "version": 1, "poses": [{"frame": 0, "time_s": 0,
          "position_m": [0, 0, 0], "heading_deg": 0, "pitch_deg": 120, "fov_deg": 60}]})";
  EXPECT_NE(errorOf(pitch).find("poses[0].pitch_deg"), std::string::npos) << errorOf(pitch);
}

// Found by fuzz_camera_path: a number too large for a double made the JSON library throw an
// exception the reader did not expect, and `polis fly --path` would have terminated.
TEST(CameraPath, WhatTheJsonLibraryRefusesIsACameraPathError) {
  const std::string overflow =
      R"({"format": "polis-camera-path", "version": 3e333333333333, "poses": []})";
  EXPECT_NE(errorOf(overflow).find("p.json"), std::string::npos) << errorOf(overflow);
  const std::string wrong_type = R"({"format": 5, "version": 1, "poses": []})";
  EXPECT_NE(errorOf(wrong_type).find("p.json"), std::string::npos) << errorOf(wrong_type);
}

TEST(CameraPath, MissingFileNamesIt) {
  try {
    loadCameraPath("/nonexistent/polis/path.json");
    FAIL() << "no error";
  } catch (const CameraPathError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/polis/path.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace polis
