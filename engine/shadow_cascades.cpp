#include "engine/shadow_cascades.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "engine/camera.hpp"

namespace polis {

bool parseShadowSwitch(std::string_view text, bool& enabled) {
  if (text == "on") return enabled = true, true;
  if (text == "off") return enabled = false, true;
  return false;
}

uint32_t shadowMapSize(const ShadowOptions& options, uint32_t width, uint32_t height) {
  if (options.map_size != 0) return std::clamp(options.map_size, 64u, 8192u);
  uint32_t size = 64;
  while (size < std::max(width, height) && size < 2048) size *= 2;
  return size;
}

std::array<double, kMaxShadowCascades + 1> cascadeSplits(double near_m, double far_m,
                                                         uint32_t count, double lambda) {
  std::array<double, kMaxShadowCascades + 1> splits{};
  count = std::clamp(count, 1u, kMaxShadowCascades);
  lambda = std::clamp(lambda, 0.0, 1.0);
  for (uint32_t i = 0; i <= count; ++i) {
    const double t = double(i) / double(count);
    const double logarithmic = near_m * std::pow(far_m / near_m, t);
    const double uniform = near_m + (far_m - near_m) * t;
    splits[i] = lambda * logarithmic + (1.0 - lambda) * uniform;
  }
  splits[0] = near_m;  // exact ends, whatever pow rounds to
  splits[count] = far_m;
  for (uint32_t i = count + 1; i <= kMaxShadowCascades; ++i) splits[i] = far_m;
  return splits;
}

LightBasis lightBasis(const glm::dvec3& to_sun) {
  LightBasis basis;
  basis.to_sun = glm::normalize(to_sun);
  const glm::dvec3 forward = -basis.to_sun;
  glm::dvec3 right = glm::cross(forward, glm::dvec3(0, 0, 1));
  // At the zenith any horizontal right will do; north keeps it defined.
  if (glm::length(right) < 1e-6) right = glm::cross(forward, glm::dvec3(0, 1, 0));
  basis.right = glm::normalize(right);
  basis.up = glm::cross(basis.right, forward);
  return basis;
}

void frustumSliceSphere(const Camera& camera, double aspect, double near_m, double far_m,
                        glm::dvec3& center, double& radius_m) {
  const double tan_half = std::tan(glm::radians(camera.fov_deg) * 0.5);
  // Squared half-diagonal of the slice's cross-section per metre of view distance.
  const double k2 = tan_half * tan_half * (1.0 + aspect * aspect);
  // Equidistant from a near and a far corner; past the far face the far face's circle holds
  // the near corners too.
  double along = 0.5 * (near_m + far_m) * (1.0 + k2);
  if (along >= far_m) {
    along = far_m;
    radius_m = std::sqrt(k2) * far_m;
  } else {
    radius_m = std::sqrt((far_m - along) * (far_m - along) + k2 * far_m * far_m);
  }
  center = camera.position + cameraForward(camera) * along;
}

ShadowCascade fitShadowCascade(const Camera& camera, double aspect, double fit_near_m, double far_m,
                               const glm::dvec3& to_sun, uint32_t map_size) {
  ShadowCascade cascade;
  cascade.near_m = cascade.fit_near_m = fit_near_m;
  cascade.far_m = far_m;
  glm::dvec3 center;
  double r = 0;
  frustumSliceSphere(camera, aspect, fit_near_m, far_m, center, r);
  cascade.radius_m = r;
  cascade.texel_m = 2.0 * r / double(map_size);

  // The sphere's radius depends on the frustum's shape alone, so the texel size is fixed and
  // snapping the centre to it pins the grid to the world.
  const LightBasis b = lightBasis(to_sun);
  const double t = cascade.texel_m;
  const double x = std::round(glm::dot(b.right, center) / t) * t;
  const double y = std::round(glm::dot(b.up, center) / t) * t;
  const double h = std::round(glm::dot(b.to_sun, center) / t) * t;
  cascade.center = b.right * x + b.up * y + b.to_sun * h;

  glm::dmat4 view(1.0);
  for (int column = 0; column < 3; ++column) {
    view[column][0] = b.right[column];
    view[column][1] = b.up[column];
    view[column][2] = b.to_sun[column];
  }
  view[3][0] = -x;
  view[3][1] = -y;
  view[3][2] = -h;

  // View z (towards the sun) from -r to r + reach maps to depth 0 .. 1: reversed like the
  // camera's, so the modules' depth pipelines (GREATER) keep the surface nearest the sun.
  const double range = 2.0 * r + kShadowCasterReachM;
  glm::dmat4 projection(0.0);
  projection[0][0] = 1.0 / r;
  projection[1][1] = -1.0 / r;  // the camera's clip y flip: same winding, same culling
  projection[2][2] = 1.0 / range;
  projection[3][2] = r / range;
  projection[3][3] = 1.0;
  cascade.depth_range_m = range;
  cascade.view_proj = glm::mat4(projection * view);
  return cascade;
}

ShadowCascades computeShadowCascades(const Camera& camera, double aspect, const glm::dvec3& to_sun,
                                     const ShadowOptions& options) {
  ShadowCascades result;
  if (!options.enabled || glm::length(to_sun) <= 0.0) return result;
  if (glm::normalize(to_sun).z <= 0.0) return result;  // the sun below the horizon
  const uint32_t count = std::clamp(options.cascades, 1u, kMaxShadowCascades);
  const uint32_t size = shadowMapSize(options, 0, 0);
  const double near_m = std::max(camera.near_m, 0.01);
  // From high up the city lies beyond any street-level distance: reach kShadowHeightFactor
  // times the camera's height at least (aerial views keep their shadows, texels grow with the
  // pixels' footprint).
  const double far_m =
      std::max({double(options.distance_m), near_m * 2.0, kShadowHeightFactor * camera.position.z});
  const auto splits = cascadeSplits(near_m, far_m, count, options.split_lambda);
  result.count = count;
  for (uint32_t i = 0; i < count; ++i) {
    const double band = i == 0 ? 0.0 : kShadowBlendFraction * (splits[i] - splits[i - 1]);
    result.cascades[i] =
        fitShadowCascade(camera, aspect, splits[i] - band, splits[i + 1], to_sun, size);
    result.cascades[i].near_m = splits[i];
  }
  return result;
}

}  // namespace polis
