#pragma once
// Cascaded shadow map math, on the CPU (no Vulkan): split distances, and per cascade an
// orthographic light projection fitted to the bounding sphere of its slice of the view
// frustum and snapped to whole shadow texels, so that its texel grid stays fixed in the world
// while the camera moves or turns (no shimmering edges). tests/unit/engine/shadow_cascades.cpp.
#include <array>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "engine/renderer.hpp"
#include "engine/shadow_options.hpp"

namespace polis {

// How far towards the sun beyond a cascade's sphere casters are still drawn into it (m): the
// tallest towers of a city at a low sun.
inline constexpr double kShadowCasterReachM = 300;
// The shadowed range reaches at least this many times the camera's height above z = 0.
inline constexpr double kShadowHeightFactor = 3.0;
// Share of each cascade's depth range, at its far end, over which shading blends into the
// next cascade (or, for the last, fades out); the next cascade is fitted to cover it too.
inline constexpr double kShadowBlendFraction = 0.1;

// Split distances along the view axis (m): count + 1 values from near_m to far_m, rising;
// split i blends lambda * near (far / near)^(i / count) with (1 - lambda) * the uniform split.
// Preconditions: 0 < near_m < far_m, count >= 1.
std::array<double, kMaxShadowCascades + 1> cascadeSplits(double near_m, double far_m,
                                                         uint32_t count, double lambda);

// Light-space basis for a sun direction: forward = -to_sun, right horizontal (from north when
// the sun stands at the zenith), up = right x forward; the same handedness as viewMatrix().
struct LightBasis {
  glm::dvec3 right, up, to_sun;
};
LightBasis lightBasis(const glm::dvec3& to_sun);

struct ShadowCascade {
  glm::mat4 view_proj{1.0f};     // world -> Vulkan clip: x, y in [-1, 1] over the box, depth
                                 // reversed (1 at the sunward face, 0 at the far face)
  glm::dvec3 center{0};          // the sphere's centre, snapped (world m)
  double radius_m = 0;           // the sphere's radius: the box is 2r x 2r across
  double texel_m = 0;            // world size of one shadow texel (2r / map size)
  double depth_range_m = 0;      // world depth the [0, 1] range covers
  double near_m = 0, far_m = 0;  // view distances this cascade is selected for
  double fit_near_m = 0;         // where its box's slice begins: near_m less the previous band
};

// Bounding sphere of the camera's frustum between view distances near_m and far_m (the
// smallest sphere holding the slice's eight corners): its centre lies on the view axis.
void frustumSliceSphere(const Camera& camera, double aspect, double near_m, double far_m,
                        glm::dvec3& center, double& radius_m);

// One cascade's projection for the slice fit_near_m .. far_m: box across the slice's sphere,
// reaching kShadowCasterReachM further towards the sun; its centre snapped to whole texels of
// the light-space grid (and its depth to whole texels along the light), so moving the camera
// moves the box by whole texels or not at all.
ShadowCascade fitShadowCascade(const Camera& camera, double aspect, double fit_near_m, double far_m,
                               const glm::dvec3& to_sun, uint32_t map_size);

struct ShadowCascades {
  uint32_t count = 0;  // 0: no shadows this frame
  std::array<ShadowCascade, kMaxShadowCascades> cascades{};
};

// Every cascade of a frame; options clamped to their documented ranges, map_size resolved by
// the caller (shadowMapSize: 0 here means 64).
ShadowCascades computeShadowCascades(const Camera& camera, double aspect, const glm::dvec3& to_sun,
                                     const ShadowOptions& options);

}  // namespace polis
