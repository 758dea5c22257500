// Viewer camera motion: walk mode follows the terrain at eye height, bird's-eye flies along the
// view, looking turns and clamps, the wheel scales the speed.
#include "apps/fly/fly_controls.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace polis {
namespace {

// A slope rising 0.1 m per metre east, plus a bump.
double slope(double x, double y) { return 0.1 * x + 2.0 * std::sin(y * 0.05); }

TEST(FlyControls, WalkKeepsEyeHeightAboveTheTerrain) {
  FlyController controller;
  Camera camera;
  camera.position = {0, 0, 80};
  camera.pitch_deg = -30;
  controller.setMode(FlyMode::Walk, camera, slope);
  EXPECT_DOUBLE_EQ(camera.position.z, slope(0, 0) + FlyController::kEyeHeightM);
  EXPECT_EQ(camera.pitch_deg, 0);
  camera.heading_deg = 90;  // east, uphill
  FlyInput input;
  input.forward = 1;
  for (int i = 0; i < 100; ++i) controller.update(camera, input, 0.1, slope);
  EXPECT_NEAR(camera.position.x, 100 * 0.1 * controller.walk_speed_mps, 1e-9);
  EXPECT_NEAR(camera.position.y, 0, 1e-9);
  EXPECT_DOUBLE_EQ(camera.position.z,
                   slope(camera.position.x, camera.position.y) + FlyController::kEyeHeightM);
  // Looking down while walking moves level all the same.
  camera.pitch_deg = -60;
  const double x = camera.position.x;
  controller.update(camera, input, 1.0, slope);
  EXPECT_NEAR(camera.position.x - x, controller.walk_speed_mps, 1e-9);
}

TEST(FlyControls, BirdsEyeFliesAlongTheViewAndStaysAboveGround) {
  FlyController controller;
  Camera camera;
  camera.position = {0, 0, 100};
  camera.heading_deg = 0;  // north
  camera.pitch_deg = -45;
  FlyInput input;
  input.forward = 1;
  controller.update(camera, input, 1.0, {});
  const double step = controller.birdseye_speed_mps / std::sqrt(2.0);
  EXPECT_NEAR(camera.position.y, step, 1e-9);
  EXPECT_NEAR(camera.position.z, 100 - step, 1e-9);
  input.fast = true;
  for (int i = 0; i < 100; ++i) controller.update(camera, input, 1.0, slope);
  EXPECT_GE(camera.position.z,
            slope(camera.position.x, camera.position.y) + FlyController::kMinClearanceM - 1e-9);
  FlyInput strafe;
  strafe.right = 1;
  strafe.up = -1;
  Camera c2;
  c2.position = {0, 0, 500};
  c2.heading_deg = 90;  // east: right is south
  controller.update(c2, strafe, 1.0, {});
  EXPECT_NEAR(c2.position.y, -controller.birdseye_speed_mps, 1e-9);
  EXPECT_NEAR(c2.position.z, 500 - controller.birdseye_speed_mps, 1e-9);
}

TEST(FlyControls, MouseTurnsAndPitchClamps) {
  FlyController controller;
  Camera camera;
  camera.heading_deg = 350;
  camera.pitch_deg = 0;
  FlyInput look;
  look.look_dx_px = 100 / controller.look_deg_per_px / 5;  // +20 degrees
  look.look_dy_px = 1e6;                                   // far down
  controller.update(camera, look, 0.0, {});
  EXPECT_NEAR(camera.heading_deg, 10, 1e-9);
  EXPECT_EQ(camera.pitch_deg, -FlyController::kMaxPitchDeg);
}

TEST(FlyControls, WheelScalesTheCurrentModesSpeed) {
  FlyController controller;
  const double walk = controller.walk_speed_mps;
  applyWheel(controller, 2);
  EXPECT_NEAR(controller.birdseye_speed_mps, 40 * 1.25 * 1.25, 1e-9);
  EXPECT_EQ(controller.walk_speed_mps, walk);
  applyWheel(controller, -1000);
  EXPECT_EQ(controller.birdseye_speed_mps, 0.1);
}

}  // namespace
}  // namespace polis
