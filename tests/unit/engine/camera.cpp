// Camera conventions: compass heading, reversed-Z infinite projection, Vulkan clip y down.
#include "engine/camera.hpp"

#include <gtest/gtest.h>

#include <glm/vec4.hpp>

namespace polis {
namespace {

glm::dvec3 toNdc(const Camera& camera, const glm::dvec3& world) {
  const glm::dvec4 clip = reversedInfiniteProjection(camera.fov_deg, 1.0, camera.near_m) *
                          viewMatrix(camera) * glm::dvec4(world, 1.0);
  return glm::dvec3(clip) / clip.w;
}

TEST(Camera, HeadingIsCompassDegrees) {
  Camera camera;
  camera.pitch_deg = 0;
  camera.heading_deg = 0;
  EXPECT_NEAR(cameraForward(camera).y, 1.0, 1e-12);
  camera.heading_deg = 90;
  EXPECT_NEAR(cameraForward(camera).x, 1.0, 1e-12);
  camera.pitch_deg = 90;
  EXPECT_NEAR(cameraForward(camera).z, 1.0, 1e-12);
}

TEST(Camera, ReversedInfiniteDepth) {
  Camera camera;
  camera.position = {100, 200, 10};
  camera.heading_deg = 90;  // east
  camera.pitch_deg = 0;
  camera.near_m = 0.5;
  const glm::dvec3 at_near = toNdc(camera, camera.position + glm::dvec3(0.5, 0, 0));
  EXPECT_NEAR(at_near.z, 1.0, 1e-9);
  EXPECT_NEAR(at_near.x, 0.0, 1e-9);
  EXPECT_NEAR(at_near.y, 0.0, 1e-9);
  const glm::dvec3 far = toNdc(camera, camera.position + glm::dvec3(1e7, 0, 0));
  EXPECT_GT(far.z, 0.0);
  EXPECT_LT(far.z, 1e-7);
  EXPECT_GT(toNdc(camera, camera.position + glm::dvec3(10, 0, 0)).z,
            toNdc(camera, camera.position + glm::dvec3(20, 0, 0)).z);  // nearer is greater
}

TEST(Camera, UpIsTopRightIsRight) {
  Camera camera;
  camera.heading_deg = 0;  // north; east is to the right
  camera.pitch_deg = 0;
  EXPECT_LT(toNdc(camera, {0, 10, 3}).y, 0.0);  // above: Vulkan clip y < 0 is the top row
  EXPECT_GT(toNdc(camera, {3, 10, 0}).x, 0.0);  // east: right half
}

TEST(Camera, LookingStraightDownIsWellDefined) {
  Camera camera;
  camera.position = {0, 0, 100};
  camera.heading_deg = 0;
  camera.pitch_deg = -90;
  const glm::dvec3 north_point = toNdc(camera, {0, 10, 0});
  EXPECT_TRUE(std::isfinite(north_point.x) && std::isfinite(north_point.y));
  EXPECT_LT(north_point.y, 0.0);  // heading north stays the top of the image
}

}  // namespace
}  // namespace polis
