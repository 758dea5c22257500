#include "engine/camera.hpp"

#include <cmath>
#include <glm/trigonometric.hpp>

namespace polis {

glm::dvec3 cameraForward(const Camera& camera) {
  const double heading = glm::radians(camera.heading_deg);
  const double pitch = glm::radians(camera.pitch_deg);
  return {std::sin(heading) * std::cos(pitch), std::cos(heading) * std::cos(pitch),
          std::sin(pitch)};
}

glm::dmat4 viewMatrix(const Camera& camera) {
  const double heading = glm::radians(camera.heading_deg);
  const glm::dvec3 forward = cameraForward(camera);
  // Right comes from the heading alone, so looking straight up or down stays well defined.
  const glm::dvec3 right{std::cos(heading), -std::sin(heading), 0.0};
  const glm::dvec3 up = glm::cross(right, forward);
  glm::dmat4 view(1.0);
  for (int column = 0; column < 3; ++column) {
    view[column][0] = right[column];
    view[column][1] = up[column];
    view[column][2] = -forward[column];
  }
  view[3][0] = -glm::dot(right, camera.position);
  view[3][1] = -glm::dot(up, camera.position);
  view[3][2] = glm::dot(forward, camera.position);
  return view;
}

glm::dmat4 reversedInfiniteProjection(double fov_y_deg, double aspect, double near_m) {
  const double focal = 1.0 / std::tan(glm::radians(fov_y_deg) * 0.5);
  glm::dmat4 projection(0.0);
  projection[0][0] = focal / aspect;
  projection[1][1] = -focal;  // Vulkan clip y points down
  projection[2][3] = -1.0;    // w = distance in front of the camera
  projection[3][2] = near_m;  // z = near, so depth = near / distance
  return projection;
}

glm::mat4 viewProjection(const Camera& camera, double aspect) {
  return glm::mat4(reversedInfiniteProjection(camera.fov_deg, aspect, camera.near_m) *
                   viewMatrix(camera));
}

}  // namespace polis
