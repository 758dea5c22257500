#include "apps/fly/fly_controls.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "engine/camera.hpp"

namespace polis {
namespace {

double groundAt(const GroundHeight& ground, const glm::dvec3& p) {
  return ground ? ground(p.x, p.y) : 0.0;
}

}  // namespace

void FlyController::update(Camera& camera, const FlyInput& input, double dt_s,
                           const GroundHeight& ground) const {
  camera.heading_deg = std::fmod(camera.heading_deg + input.look_dx_px * look_deg_per_px, 360.0);
  if (camera.heading_deg < 0) camera.heading_deg += 360;
  camera.pitch_deg = std::clamp(camera.pitch_deg - input.look_dy_px * look_deg_per_px,
                                -kMaxPitchDeg, kMaxPitchDeg);

  const double h = glm::radians(camera.heading_deg);
  const glm::dvec3 level_forward{std::sin(h), std::cos(h), 0};
  const glm::dvec3 right{std::cos(h), -std::sin(h), 0};
  const double step = speed() * (input.fast ? kFastFactor : 1.0) * std::max(dt_s, 0.0);
  if (mode == FlyMode::Walk) {
    camera.position += (level_forward * input.forward + right * input.right) * step;
    camera.position.z = groundAt(ground, camera.position) + kEyeHeightM;
    return;
  }
  camera.position += (cameraForward(camera) * input.forward + right * input.right +
                      glm::dvec3(0, 0, 1) * input.up) *
                     step;
  camera.position.z =
      std::max(camera.position.z, groundAt(ground, camera.position) + kMinClearanceM);
}

void FlyController::setMode(FlyMode next, Camera& camera, const GroundHeight& ground) {
  mode = next;
  if (mode != FlyMode::Walk) return;
  camera.position.z = groundAt(ground, camera.position) + kEyeHeightM;
  camera.pitch_deg = 0;
}

void applyWheel(FlyController& controller, double wheel_steps) {
  double& speed = controller.speed();
  speed = std::clamp(speed * std::pow(FlyController::kWheelFactor, wheel_steps), 0.1, 5000.0);
}

}  // namespace polis
