#pragma once
// View-frustum tests on the CPU for culling whole pieces of static geometry (terrain chunks)
// before they are drawn. Planes come from the frame's view-projection (engine/camera.hpp:
// Vulkan clip space, reversed-Z, infinite far plane), so there is no far plane to test.
#include <array>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace polis {

struct Frustum {
  // Left, right, bottom, top, near: inside where dot(plane.xyz, p) + plane.w >= 0.
  std::array<glm::dvec4, 5> planes;
};

Frustum frustumFromViewProjection(const glm::mat4& view_proj);

// False only when the box [lo, hi] lies entirely outside one plane (conservative: a box near
// a frustum corner may be kept although it is outside).
bool mayBeVisible(const Frustum& frustum, glm::vec3 lo, glm::vec3 hi);

}  // namespace polis
