// polis fly in a real window under Xvfb (lavapipe presents through X11), with validation on:
// the presented image equals polis render's of the same camera, camera paths play back
// deterministically, frame by frame, and the ImGui overlay draws without validation messages.
#include <OpenImageIO/imagebuf.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "apps/fly/camera_path.hpp"
#include "../support/shell_run.hpp"

namespace {

namespace fs = std::filesystem;

using CommandRun = polis::test::ShellRun;

CommandRun shell(const std::string& command) { return polis::test::runShell(command); }

bool haveXvfb() { return shell("command -v xvfb-run && command -v Xvfb").exit_code == 0; }

#define REQUIRE_XVFB()                                                                   \
  if (!haveXvfb())                                                                       \
  GTEST_SKIP() << "xvfb-run/Xvfb not installed (scripts/setup.sh installs xvfb): polis " \
                  "fly needs an X server for its window"

std::string polis() { return std::string("POLIS_VALIDATE=1 ") + POLIS_BINARY; }

// -a: a free display number, so tests may run in parallel.
CommandRun fly(const std::string& args) {
  return shell("xvfb-run -a -s '-screen 0 1280x1024x24' env POLIS_VALIDATE=1 " +
               std::string(POLIS_BINARY) + " fly --strict " + args);
}

std::string scene(const std::string& name) {
  return (fs::path(POLIS_TEST_DATA_DIR) / "scenes" / (name + ".toml")).string();
}

std::string actual(const std::string& name) {
  fs::create_directories(POLIS_ACTUAL_DIR);
  const fs::path file = fs::path(POLIS_ACTUAL_DIR) / name;
  fs::remove(file);
  return file.string();
}

struct Rgba {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;
};

Rgba readPng(const std::string& file) {
  Rgba image;
  OIIO::ImageBuf buf(file);
  if (!buf.read(0, 0, true, OIIO::TypeDesc::UINT8)) return image;
  image.width = buf.spec().width;
  image.height = buf.spec().height;
  image.pixels.resize(size_t(image.width) * image.height * 4);
  buf.get_pixels(OIIO::ROI(0, image.width, 0, image.height, 0, 1, 0, 4), OIIO::TypeDesc::UINT8,
                 image.pixels.data());
  return image;
}

struct Difference {
  double bad_fraction = 1;  // pixels with a channel off by more than 10 %
  double mean_error = 1;    // mean absolute channel error, 0..1
};

Difference compare(const Rgba& a, const Rgba& b) {
  Difference d;
  if (a.width != b.width || a.height != b.height || a.pixels.empty()) return d;
  size_t bad = 0;
  double sum = 0;
  for (size_t p = 0; p < a.pixels.size() / 4; ++p) {
    bool off = false;
    for (int c = 0; c < 3; ++c) {
      const int e = std::abs(int(a.pixels[p * 4 + c]) - int(b.pixels[p * 4 + c]));
      sum += e / 255.0;
      off = off || e > 25;
    }
    bad += off;
  }
  const double pixels = double(a.pixels.size() / 4);
  d.bad_fraction = bad / pixels;
  d.mean_error = sum / (pixels * 3);
  return d;
}

void expectClean(const CommandRun& run) {
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.output.find("[vulkan"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("vulkan validation:"), std::string::npos) << run.output;
}

TEST(FlyWindow, PresentedImageMatchesTheOffscreenRender) {
  REQUIRE_XVFB();
  const std::string offscreen = actual("fly_block_render.png");
  const std::string window = actual("fly_block_window.png");
  const CommandRun render = shell(polis() + " render --strict --quiet --scene " + scene("block") +
                                  " --size 256x256 --out " + offscreen);
  ASSERT_EQ(render.exit_code, 0) << render.output;
  const CommandRun run = fly("--scene " + scene("block") +
                             " --frames 3 --no-ui --size 256x256 --screenshot " + window);
  expectClean(run);
  const Rgba a = readPng(offscreen), b = readPng(window);
  ASSERT_EQ(b.width, 256) << run.output;
  ASSERT_EQ(b.height, 256);
  const Difference d = compare(a, b);
  EXPECT_LE(d.bad_fraction, 0.001);
  EXPECT_LE(d.mean_error, 0.002);
}

// A baked city streams its tiles in while the window draws (files read ahead on the loader's
// thread); the scripted run's last frame, settled, equals polis render's from the same tiles.
TEST(FlyWindow, BakedTilesStreamInAndMatchTheOffscreenRender) {
  REQUIRE_XVFB();
  const fs::path tiles = fs::path(POLIS_ACTUAL_DIR) / "fly_block_tiles";
  fs::remove_all(tiles);
  const CommandRun bake = shell(polis() + " bake --quiet --tile-size 30 --scene " + scene("block") +
                                " --out " + tiles.string());
  ASSERT_EQ(bake.exit_code, 0) << bake.output;
  const std::string offscreen = actual("fly_tiles_render.png");
  const std::string window = actual("fly_tiles_window.png");
  const CommandRun render = shell(polis() + " render --strict --quiet --tiles " + tiles.string() +
                                  " --size 256x256 --out " + offscreen);
  ASSERT_EQ(render.exit_code, 0) << render.output;
  const CommandRun run = fly("--tiles " + tiles.string() +
                             " --frames 12 --no-ui --size 256x256 --screenshot " + window);
  expectClean(run);
  const size_t at = run.output.find(" read ahead)");
  ASSERT_NE(at, std::string::npos) << run.output;
  const size_t open = run.output.rfind('(', at);
  EXPECT_GT(std::stoi(run.output.substr(open + 1, at - open - 1)), 0) << run.output;
  const Rgba a = readPng(offscreen), b = readPng(window);
  ASSERT_EQ(b.width, 256) << run.output;
  const Difference d = compare(a, b);
  EXPECT_LE(d.bad_fraction, 0.001);
  EXPECT_LE(d.mean_error, 0.002);
  fs::remove_all(tiles);
}

TEST(FlyWindow, CameraPathPlaybackIsDeterministicFrameByFrame) {
  REQUIRE_XVFB();
  using polis::CameraPath;
  // The view's camera in the local frame, as the viewer itself records it.
  const std::string start = actual("fly_start_path.json");
  expectClean(
      fly("--scene " + scene("block") + " --frames 1 --no-ui --size 96x96 --record " + start));
  const CameraPath recorded = polis::loadCameraPath(start);
  ASSERT_EQ(recorded.poses.size(), 1u);

  CameraPath path;
  for (int k = 0; k < 4; ++k) {
    polis::CameraPose pose = recorded.poses[0];
    pose.time_s = k * 0.5;
    pose.camera.position.x += 6.0 * k;
    pose.camera.position.z -= 4.0 * k;
    pose.camera.heading_deg += 5.0 * k;
    path.poses.push_back(pose);
  }
  const std::string path_file = actual("fly_path.json");
  polis::saveCameraPath(path_file, path);

  std::vector<Rgba> shots;
  for (int run = 0; run < 2; ++run) {
    const std::string shot = actual("fly_path_" + std::to_string(run) + ".png");
    const std::string played = actual("fly_played_" + std::to_string(run) + ".json");
    expectClean(fly("--scene " + scene("block") + " --frames 4 --no-ui --size 128x128 --path " +
                    path_file + " --record " + played + " --screenshot " + shot));
    shots.push_back(readPng(shot));
    // The camera of frame k is the path's pose k, exactly.
    const CameraPath back = polis::loadCameraPath(played);
    ASSERT_EQ(back.poses.size(), 4u);
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_EQ(back.poses[k].camera.position, path.poses[k].camera.position) << k;
      EXPECT_EQ(back.poses[k].camera.heading_deg, path.poses[k].camera.heading_deg) << k;
      EXPECT_EQ(back.poses[k].camera.pitch_deg, path.poses[k].camera.pitch_deg) << k;
      EXPECT_EQ(back.poses[k].camera.fov_deg, path.poses[k].camera.fov_deg) << k;
    }
  }
  ASSERT_FALSE(shots[0].pixels.empty());
  EXPECT_EQ(shots[0].pixels, shots[1].pixels) << "two playbacks of one path differ";

  // The last frame shows the last pose: it differs from the start view's image.
  const std::string first = actual("fly_path_first.png");
  expectClean(fly("--scene " + scene("block") + " --frames 1 --no-ui --size 128x128 --path " +
                  path_file + " --screenshot " + first));
  EXPECT_GT(compare(readPng(first), shots[0]).bad_fraction, 0.05);
}

TEST(FlyWindow, OverlayDrawsWithoutValidationMessages) {
  REQUIRE_XVFB();
  const std::string plain = actual("fly_overlay_off.png");
  const std::string overlay = actual("fly_overlay_on.png");
  expectClean(fly("--scene " + scene("block") + " --frames 2 --no-ui --size 320x240 --screenshot " +
                  plain));
  expectClean(
      fly("--scene " + scene("block") + " --frames 3 --size 320x240 --screenshot " + overlay));
  const Rgba a = readPng(plain), b = readPng(overlay);
  ASSERT_EQ(b.width, 320);
  // The panel and the frame-rate overlay cover part of the image.
  EXPECT_GT(compare(a, b).bad_fraction, 0.02);
}

TEST(FlyWindow, BadCameraPathIsReportedWithLineAndColumn) {
  const std::string bad = actual("fly_bad_path.json");
  FILE* f = std::fopen(bad.c_str(), "w");
  ASSERT_TRUE(f);
  std::fputs("{\n \"format\": \"polis-camera-path\",\n \"poses\": [ }\n", f);
  std::fclose(f);
  // Read before any window is opened: needs no X server.
  const CommandRun run =
      shell(polis() + " fly --frames 1 --scene " + scene("block") + " --path " + bad);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(bad + ":3:"), std::string::npos) << run.output;
}

TEST(FlyWindow, ResizeRecreatesTheSwapchain) {
  REQUIRE_XVFB();
  const std::string shot = actual("fly_resized.png");
  const CommandRun run =
      fly("--scene " + scene("block") +
          " --frames 8 --no-ui --size 160x120 --resize-to 240x200 --screenshot " + shot);
  expectClean(run);
  const Rgba image = readPng(shot);
  EXPECT_EQ(image.width, 240) << run.output;
  EXPECT_EQ(image.height, 200);
}

TEST(FlyWindow, WalkModeStandsOnTheGround) {
  REQUIRE_XVFB();
  const std::string recorded = actual("fly_walk.json");
  expectClean(fly("--scene " + scene("block") +
                  " --walk --frames 2 --no-ui --size 96x96 --record " + recorded));
  const polis::CameraPath path = polis::loadCameraPath(recorded);
  ASSERT_EQ(path.poses.size(), 2u);
  // The block scene has no DEM: flat ground at 0 m, the eye 1.7 m above it, looking level.
  for (const polis::CameraPose& pose : path.poses) {
    EXPECT_DOUBLE_EQ(pose.camera.position.z, 1.7);
    EXPECT_EQ(pose.camera.pitch_deg, 0);
  }
}

}  // namespace
