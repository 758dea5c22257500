#include "engine/frustum.hpp"

#include <cmath>

namespace polis {

Frustum frustumFromViewProjection(const glm::mat4& view_proj) {
  // Clip-space conditions -w <= x, y <= w and z <= w (z = w at the near plane); rows of the
  // matrix (glm is column-major: m[column][row]) combine into the plane equations.
  const glm::dmat4 m(view_proj);
  auto row = [&](int r) { return glm::dvec4(m[0][r], m[1][r], m[2][r], m[3][r]); };
  const glm::dvec4 x = row(0), y = row(1), z = row(2), w = row(3);
  Frustum f{{w + x, w - x, w + y, w - y, w - z}};
  for (glm::dvec4& p : f.planes) {
    const double len = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    if (len > 0) p /= len;
  }
  return f;
}

bool mayBeVisible(const Frustum& frustum, glm::vec3 lo, glm::vec3 hi) {
  for (const glm::dvec4& p : frustum.planes) {
    // The box corner furthest along the plane's normal.
    const glm::dvec3 c(p.x >= 0 ? hi.x : lo.x, p.y >= 0 ? hi.y : lo.y, p.z >= 0 ? hi.z : lo.z);
    if (p.x * c.x + p.y * c.y + p.z * c.z + p.w < 0) return false;
  }
  return true;
}

}  // namespace polis
