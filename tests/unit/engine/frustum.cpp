// Frustum culling of boxes against the camera's reversed-Z, infinite-far view-projection.
#include "engine/frustum.hpp"

#include <gtest/gtest.h>

#include "engine/camera.hpp"

namespace polis {
namespace {

// A camera at 10 m looking east, level, 60 degrees vertical field of view, 16:9.
Frustum eastFrustum() {
  Camera camera;
  camera.position = {1000, 2000, 10};
  camera.heading_deg = 90;
  camera.pitch_deg = 0;
  camera.fov_deg = 60;
  return frustumFromViewProjection(viewProjection(camera, 16.0 / 9.0));
}

bool visible(const Frustum& f, glm::vec3 centre, float half) {
  return mayBeVisible(f, centre - glm::vec3(half), centre + glm::vec3(half));
}

TEST(Frustum, KeepsBoxesInFrontAndDropsThoseBehindOrBeside) {
  const Frustum f = eastFrustum();
  EXPECT_TRUE(visible(f, {1100, 2000, 10}, 5));     // straight ahead
  EXPECT_TRUE(visible(f, {51000, 2000, 10}, 5));    // far away: no far plane
  EXPECT_FALSE(visible(f, {900, 2000, 10}, 5));     // behind
  EXPECT_FALSE(visible(f, {1100, 2200, 10}, 5));    // far to the left (north)
  EXPECT_FALSE(visible(f, {1100, 1800, 10}, 5));    // far to the right
  EXPECT_FALSE(visible(f, {1100, 2000, 200}, 5));   // above the top edge
  EXPECT_FALSE(visible(f, {1100, 2000, -200}, 5));  // below the bottom edge
  EXPECT_FALSE(visible(f, {1000.2f, 2000, 10}, 0.1f));  // inside the near plane (0.5 m)
}

TEST(Frustum, KeepsBoxesThatStraddleAnEdge) {
  const Frustum f = eastFrustum();
  // Half the horizontal field of view at 100 m: atan(tan(30 deg) * 16/9) = 45.8 deg, ~103 m.
  EXPECT_TRUE(visible(f, {1100, 2000 + 103, 10}, 3));
  EXPECT_FALSE(visible(f, {1100, 2000 + 110, 10}, 3));
  // A big ground chunk under the camera, reaching in front of it.
  EXPECT_TRUE(mayBeVisible(f, {900, 1900, -5}, {1100, 2100, 0}));
}

}  // namespace
}  // namespace polis
