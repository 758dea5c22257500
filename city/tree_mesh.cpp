#include "city/tree_mesh.hpp"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace polis {
namespace {

// Few segments: thousands of trees are drawn, and at city distances a crown is a few pixels.
constexpr int kSegments = 6;
constexpr int kCrownRings = 4;
const glm::vec3 kBark(0.22f, 0.15f, 0.09f);

struct Shape {
  float trunk_radius, trunk_top;  // fractions of the height
  float crown_bottom, crown_radius;
  bool cone;
  glm::vec3 leaves;  // linear albedo
};

Shape shapeOf(TreeModel model) {
  switch (model) {
    case TreeModel::Pine: return {0.03f, 0.25f, 0.15f, 0.26f, true, {0.05f, 0.13f, 0.06f}};
    case TreeModel::PineSmall: return {0.035f, 0.2f, 0.12f, 0.3f, true, {0.06f, 0.15f, 0.07f}};
    case TreeModel::BroadleafSmall:
      return {0.04f, 0.45f, 0.3f, 0.36f, false, {0.12f, 0.22f, 0.06f}};
    case TreeModel::Park: return {0.035f, 0.45f, 0.35f, 0.3f, false, {0.10f, 0.24f, 0.07f}};
    case TreeModel::BroadleafLarge: break;
  }
  return {0.04f, 0.4f, 0.25f, 0.4f, false, {0.08f, 0.19f, 0.05f}};
}

void addVertex(PropMesh& mesh, glm::vec3 p, glm::vec3 n, glm::vec3 colour) {
  mesh.vertices.push_back({p, glm::normalize(n), colour, glm::vec2(-1), 0});
}

// A ring-by-ring surface of revolution: radius(t), z(t) for t in [0, 1] over `rings` steps,
// normals from the profile's slope. Closed at either end by the profile reaching radius 0.
void addRevolution(PropMesh& mesh, int rings, glm::vec3 colour, auto profile) {
  const auto base = static_cast<uint32_t>(mesh.vertices.size());
  for (int r = 0; r <= rings; ++r) {
    const float t = static_cast<float>(r) / rings;
    const glm::vec2 here = profile(t);  // (radius, z)
    const float dt = 1.0f / rings;
    const glm::vec2 slope = profile(std::fmin(t + dt / 2, 1.0f)) - profile(std::fmax(t - dt / 2, 0.0f));
    for (int s = 0; s < kSegments; ++s) {
      const float a = 2 * std::numbers::pi_v<float> * s / kSegments;
      const glm::vec3 radial(std::cos(a), std::sin(a), 0);
      // Outward normal: the profile tangent (dr, dz) turned a quarter towards the outside.
      const glm::vec3 normal = radial * slope.y - glm::vec3(0, 0, slope.x);
      addVertex(mesh, radial * here.x + glm::vec3(0, 0, here.y),
                glm::length(normal) > 1e-6f ? normal : glm::vec3(0, 0, here.y > 0.5f ? 1 : -1),
                colour);
    }
  }
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < kSegments; ++s) {
      const uint32_t a = base + r * kSegments + s;
      const uint32_t b = base + r * kSegments + (s + 1) % kSegments;
      const uint32_t c = a + kSegments, d = b + kSegments;
      mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
    }
}

}  // namespace

PropMesh buildTreeMesh(TreeModel model) {
  const Shape shape = shapeOf(model);
  PropMesh mesh;
  // Trunk: an open prism; its top is hidden inside the crown, its foot in the ground.
  addRevolution(mesh, 1, kBark, [&](float t) {
    return glm::vec2(shape.trunk_radius, t * shape.trunk_top);
  });
  const float crown_height = 1.0f - shape.crown_bottom;
  if (shape.cone) {
    // Cone from a closed base (radius 0 at the axis) out to the rim and up to the apex.
    addRevolution(mesh, 2, shape.leaves, [&](float t) {
      if (t <= 0.5f) return glm::vec2(shape.crown_radius * t * 2, shape.crown_bottom);
      return glm::vec2(shape.crown_radius * (1 - t) * 2,
                       shape.crown_bottom + crown_height * (t - 0.5f) * 2);
    });
  } else {
    // Ellipsoid from the bottom pole to the top pole.
    addRevolution(mesh, kCrownRings, shape.leaves, [&](float t) {
      const float angle = std::numbers::pi_v<float> * t;
      return glm::vec2(shape.crown_radius * std::sin(angle),
                       shape.crown_bottom + crown_height * (1 - std::cos(angle)) / 2);
    });
  }
  return mesh;
}

}  // namespace polis
