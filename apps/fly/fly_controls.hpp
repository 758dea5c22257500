#pragma once
// Camera motion for `polis fly`, free of any window system so it can be tested: WASD moves,
// Q/E go down/up, the mouse turns, the wheel scales the speed, shift runs. Bird's-eye mode
// flies along the view direction; walk mode keeps the eye kEyeHeightM above the terrain and
// moves level, following the ground's height.
#include <functional>

#include "engine/renderer.hpp"

namespace polis {

enum class FlyMode { BirdsEye, Walk };

// Input of one frame; axes in [-1, 1].
struct FlyInput {
  double forward = 0;                     // W +1, S -1
  double right = 0;                       // D +1, A -1
  double up = 0;                          // E +1, Q -1 (bird's-eye only)
  bool fast = false;                      // shift
  double look_dx_px = 0, look_dy_px = 0;  // mouse movement while looking (right = turn right)
  double wheel_steps = 0;                 // scroll: each step scales the speed by kWheelFactor
};

// Terrain height (metres, local frame) under (x, y).
using GroundHeight = std::function<double(double x_m, double y_m)>;

struct FlyController {
  static constexpr double kEyeHeightM = 1.7;     // walk mode: standing eye height
  static constexpr double kMinClearanceM = 1.0;  // bird's-eye: never below the ground plus this
  static constexpr double kFastFactor = 5;       // shift
  static constexpr double kWheelFactor = 1.25;
  static constexpr double kMaxPitchDeg = 89;  // view matrix is defined at 90 but turning is not

  FlyMode mode = FlyMode::BirdsEye;
  double birdseye_speed_mps = 40;
  double walk_speed_mps = 1.4;  // a walking pace
  double look_deg_per_px = 0.15;

  // Advances `camera` by `input` over dt_s seconds. `ground` may be empty (flat at z = 0).
  void update(Camera& camera, const FlyInput& input, double dt_s, const GroundHeight& ground) const;
  // Switches mode; entering walk mode puts the eye on the ground under the camera, level.
  void setMode(FlyMode next, Camera& camera, const GroundHeight& ground);
  // The speed of the current mode, changed by the wheel (clamped to [0.1, 5000] m/s).
  double& speed() { return mode == FlyMode::Walk ? walk_speed_mps : birdseye_speed_mps; }
  double speed() const { return mode == FlyMode::Walk ? walk_speed_mps : birdseye_speed_mps; }
};

// The scroll wheel's effect on a controller's speed (separate from update() so it stays const).
void applyWheel(FlyController& controller, double wheel_steps);

}  // namespace polis
