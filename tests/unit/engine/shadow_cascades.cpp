// Cascaded shadow map math (engine/shadow_cascades): split distances, every cascade's slice of
// the view frustum inside its light box, and texel snapping that pins the box's texel grid to
// the world while the camera moves.
#include "engine/shadow_cascades.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <vector>

#include "engine/camera.hpp"

namespace polis {
namespace {

constexpr double kAspect = 16.0 / 9.0;

Camera streetCamera(double heading_deg, double pitch_deg) {
  Camera camera;
  camera.position = {1234.5, -867.25, 12.0};
  camera.heading_deg = heading_deg;
  camera.pitch_deg = pitch_deg;
  camera.fov_deg = 60;
  camera.near_m = 0.5;
  return camera;
}

// Corners of the frustum between view distances near_m and far_m.
std::vector<glm::dvec3> sliceCorners(const Camera& camera, double near_m, double far_m) {
  const glm::dmat4 view = viewMatrix(camera);
  const glm::dvec3 right(view[0][0], view[1][0], view[2][0]);
  const glm::dvec3 up(view[0][1], view[1][1], view[2][1]);
  const glm::dvec3 forward = cameraForward(camera);
  const double tan_half = std::tan(glm::radians(camera.fov_deg) * 0.5);
  std::vector<glm::dvec3> corners;
  for (double d : {near_m, far_m})
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0})
        corners.push_back(camera.position + forward * d + right * (sx * d * tan_half * kAspect) +
                          up * (sy * d * tan_half));
  return corners;
}

glm::dvec3 project(const ShadowCascade& cascade, const glm::dvec3& p) {
  const glm::dvec4 clip = glm::dmat4(cascade.view_proj) * glm::dvec4(p, 1.0);
  return glm::dvec3(clip) / clip.w;
}

const glm::dvec3 kSunMorning = glm::normalize(glm::dvec3(0.7, 0.35, 0.45));
const glm::dvec3 kSunLow = glm::normalize(glm::dvec3(-0.8, -0.3, 0.12));
const glm::dvec3 kSunZenith{0.0, 0.0, 1.0};

TEST(ShadowCascades, SplitsRiseFromNearToFar) {
  for (uint32_t count = 1; count <= kMaxShadowCascades; ++count)
    for (double lambda : {0.0, 0.5, 0.75, 1.0}) {
      const auto splits = cascadeSplits(0.5, 500.0, count, lambda);
      EXPECT_DOUBLE_EQ(splits[0], 0.5);
      EXPECT_DOUBLE_EQ(splits[count], 500.0);
      for (uint32_t i = 1; i <= count; ++i)
        EXPECT_GT(splits[i], splits[i - 1]) << count << " " << lambda;
    }
  // Logarithmic splits are nearer the camera than uniform ones.
  EXPECT_LT(cascadeSplits(0.5, 500.0, 4, 1.0)[1], cascadeSplits(0.5, 500.0, 4, 0.0)[1]);
  EXPECT_NEAR(cascadeSplits(1.0, 1000.0, 3, 1.0)[1], 10.0, 1e-9);
  EXPECT_NEAR(cascadeSplits(1.0, 1000.0, 4, 0.0)[2], 500.5, 1e-9);
}

TEST(ShadowCascades, EverySliceLiesInsideItsBox) {
  ShadowOptions options;
  options.map_size = 1024;
  for (const glm::dvec3& sun : {kSunMorning, kSunLow, kSunZenith})
    for (double heading : {0.0, 37.0, 145.0, 270.0})
      for (double pitch : {-89.0, -30.0, 0.0, 20.0}) {
        const Camera camera = streetCamera(heading, pitch);
        const ShadowCascades cascades = computeShadowCascades(camera, kAspect, sun, options);
        ASSERT_EQ(cascades.count, 4u);
        for (uint32_t i = 0; i < cascades.count; ++i) {
          const ShadowCascade& c = cascades.cascades[i];
          EXPECT_LE(c.fit_near_m, c.near_m);
          if (i > 0) {
            EXPECT_LT(c.fit_near_m, cascades.cascades[i - 1].far_m);  // the blend band
          }
          for (const glm::dvec3& corner : sliceCorners(camera, c.fit_near_m, c.far_m)) {
            const glm::dvec3 q = project(c, corner);
            EXPECT_LE(std::abs(q.x), 1.0 + 1e-5) << "cascade " << i;
            EXPECT_LE(std::abs(q.y), 1.0 + 1e-5) << "cascade " << i;
            EXPECT_GE(q.z, -1e-6);
            EXPECT_LE(q.z, 1.0 + 1e-6);
            // Casters between the slice and the sun, within reach, are in the box too, and
            // nearer the sun means greater depth (reversed, as the depth pipelines expect).
            const glm::dvec3 caster = project(c, corner + sun * (0.9 * kShadowCasterReachM));
            EXPECT_LE(caster.z, 1.0 + 1e-6);
            EXPECT_GT(caster.z, q.z);
          }
        }
      }
}

TEST(ShadowCascades, SubTexelMovesKeepTheTexelGrid) {
  ShadowOptions options;
  options.map_size = 512;
  const LightBasis basis = lightBasis(kSunMorning);
  Camera camera = streetCamera(60, -20);
  const ShadowCascades start = computeShadowCascades(camera, kAspect, kSunMorning, options);
  int changed = 0;
  for (int step = 1; step <= 40; ++step) {
    // Along the light plane (perpendicular to the sun), a third of the first cascade's texel
    // per step: boxes move by whole texels or not at all.
    const double t = start.cascades[0].texel_m;
    camera.position += basis.right * (0.33 * t) + basis.up * (0.21 * t);
    const ShadowCascades moved = computeShadowCascades(camera, kAspect, kSunMorning, options);
    for (uint32_t i = 0; i < moved.count; ++i) {
      const ShadowCascade& a = start.cascades[i];
      const ShadowCascade& b = moved.cascades[i];
      EXPECT_DOUBLE_EQ(a.texel_m, b.texel_m);
      for (int column = 0; column < 3; ++column)
        for (int row = 0; row < 4; ++row)
          EXPECT_FLOAT_EQ(a.view_proj[column][row], b.view_proj[column][row]);
      for (int axis = 0; axis < 2; ++axis) {
        // Clip [-1, 1] spans map_size texels.
        const double shift_texels =
            double(b.view_proj[3][axis] - a.view_proj[3][axis]) * options.map_size * 0.5;
        EXPECT_NEAR(shift_texels, std::round(shift_texels), 0.02) << "cascade " << i;
      }
      EXPECT_NEAR(glm::dot(b.center - a.center, basis.to_sun), 0.0, 1e-9);
      if (i == 0 && b.view_proj[3][0] != a.view_proj[3][0]) ++changed;
    }
  }
  // The box follows the camera: 40 steps of a third of a texel moved it about 13 texels.
  const ShadowCascades end = computeShadowCascades(camera, kAspect, kSunMorning, options);
  const double moved_m = glm::dot(end.cascades[0].center - start.cascades[0].center, basis.right);
  EXPECT_NEAR(moved_m, 40 * 0.33 * start.cascades[0].texel_m, start.cascades[0].texel_m);
  EXPECT_GT(changed, 0);
}

TEST(ShadowCascades, TurningKeepsTheTexelSize) {
  ShadowOptions options;
  options.map_size = 2048;
  const ShadowCascades a = computeShadowCascades(streetCamera(10, -10), kAspect, kSunLow, options);
  const ShadowCascades b = computeShadowCascades(streetCamera(200, -45), kAspect, kSunLow, options);
  for (uint32_t i = 0; i < a.count; ++i) {
    EXPECT_DOUBLE_EQ(a.cascades[i].radius_m, b.cascades[i].radius_m);
    EXPECT_DOUBLE_EQ(a.cascades[i].texel_m, 2.0 * a.cascades[i].radius_m / options.map_size);
  }
  // Nearer cascades have finer texels.
  for (uint32_t i = 1; i < a.count; ++i)
    EXPECT_LT(a.cascades[i - 1].texel_m, a.cascades[i].texel_m);
}

TEST(ShadowCascades, AerialViewsReachTheGround) {
  ShadowOptions options;
  Camera high = streetCamera(0, -38);
  high.position.z = 650;
  const ShadowCascades cascades = computeShadowCascades(high, kAspect, kSunMorning, options);
  EXPECT_DOUBLE_EQ(cascades.cascades[cascades.count - 1].far_m, 3.0 * 650);
  EXPECT_DOUBLE_EQ(
      computeShadowCascades(streetCamera(0, -10), kAspect, kSunMorning, options).cascades[3].far_m,
      options.distance_m);
}

TEST(ShadowCascades, MapSizeFollowsTheImageUnlessGiven) {
  ShadowOptions options;
  EXPECT_EQ(shadowMapSize(options, 1280, 720), 2048u);
  EXPECT_EQ(shadowMapSize(options, 384, 288), 512u);
  EXPECT_EQ(shadowMapSize(options, 192, 192), 256u);
  EXPECT_EQ(shadowMapSize(options, 3840, 2160), 2048u);
  options.map_size = 100;
  EXPECT_EQ(shadowMapSize(options, 1280, 720), 100u);
  options.map_size = 10;
  EXPECT_EQ(shadowMapSize(options, 1280, 720), 64u);
}

TEST(ShadowCascades, NoneWithoutTheSun) {
  ShadowOptions options;
  const Camera camera = streetCamera(0, -10);
  EXPECT_EQ(computeShadowCascades(camera, kAspect, {0.3, 0.2, -0.1}, options).count, 0u);
  options.enabled = false;
  EXPECT_EQ(computeShadowCascades(camera, kAspect, kSunMorning, options).count, 0u);
  options.enabled = true;
  options.cascades = 9;  // clamped
  EXPECT_EQ(computeShadowCascades(camera, kAspect, kSunMorning, options).count, kMaxShadowCascades);
  bool enabled = true;
  EXPECT_TRUE(parseShadowSwitch("off", enabled));
  EXPECT_FALSE(enabled);
  EXPECT_FALSE(parseShadowSwitch("maybe", enabled));
}

}  // namespace
}  // namespace polis
