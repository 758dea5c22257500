#pragma once
// Camera matrices for the local ENU frame (x east, y north, z up, right-handed) and Vulkan clip
// space (y down, depth in [0, 1]) with reversed-Z and an infinite far plane.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "engine/renderer.hpp"

namespace polis {

// Unit view direction: heading 0 = +y (north), 90 = +x (east); pitch above the horizon.
glm::dvec3 cameraForward(const Camera& camera);

// World -> view (camera looks down -z, +y up in view space). Well defined at pitch ±90 too.
glm::dmat4 viewMatrix(const Camera& camera);

// View -> clip: a point at distance near_m in front maps to depth 1, infinity to depth 0;
// clip y is flipped so that world up lands at the top row of the image.
glm::dmat4 reversedInfiniteProjection(double fov_y_deg, double aspect, double near_m);

// Both in double (large local coordinates), converted to float at the end.
glm::mat4 viewProjection(const Camera& camera, double aspect);

}  // namespace polis
