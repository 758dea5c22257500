// Cascaded sun shadows on the device: a 40 m tower seen from above darkens the ground on the
// side away from the sun and not on the sun side, the shadow starts at its foot (no gap), lit
// ground and the roof look exactly as without shadows (no acne), --shadows off and night skip
// the passes; validation clean.
#include <gtest/gtest.h>

#include <cstdio>
#include <glm/geometric.hpp>
#include <string>

#include "engine/camera.hpp"
#include "engine/renderer.hpp"
#include "test_meshes.hpp"

namespace polis {
namespace {

constexpr uint32_t kSize = 192;

int luma(const FrameResult& frame, glm::vec3 world, const Camera& camera) {
  const glm::vec4 clip = viewProjection(camera, 1.0) * glm::vec4(world, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  const int x = int((ndc.x * 0.5f + 0.5f) * kSize), y = int((ndc.y * 0.5f + 0.5f) * kSize);
  EXPECT_TRUE(x >= 0 && y >= 0 && x < int(kSize) && y < int(kSize)) << x << " " << y;
  const uint8_t* p = &frame.rgba[(size_t(y) * kSize + x) * 4];
  return (p[0] * 2 + p[1] * 5 + p[2]) / 8;
}

bool hasPass(const FrameResult& frame, const std::string& name) {
  for (const PassTiming& t : frame.timings)
    if (t.name == name) return true;
  return false;
}

class ShadowRender : public ::testing::Test {
 protected:
  void SetUp() override {
    renderer_ = Renderer::create({.validate = true, .gpu_name = {}});
    test::TestMesh mesh;
    test::addBox(mesh, {-4, -4, 0}, {4, 4, 40}, {0.5f, 0.45f, 0.4f});
    mesh.show(*renderer_);
    camera_.position = {0, 0, 150};
    camera_.heading_deg = 0;
    camera_.pitch_deg = -90;  // straight down, north up in the image
    options_.width = options_.height = kSize;
    options_.sun_direction = {0.4f, -0.5f, 0.75f};
    options_.shadows.map_size = 1024;
    const glm::vec3 sun = glm::normalize(options_.sun_direction);
    // Where the shadow falls on the ground: away from the sun, 40 m * cot(elevation) long.
    away_ = -glm::normalize(glm::vec3(sun.x, sun.y, 0));
    shadow_length_m_ = 40.0f * glm::length(glm::vec2(sun)) / sun.z;
    // Over the shadow's side of the tower, so that its foot there is not behind the roof.
    camera_.position += glm::dvec3(away_ * 10.0f);
  }
  void TearDown() override {
    ::testing::internal::CaptureStderr();
    renderer_.reset();
    const std::string printed = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(printed.find("[vulkan"), std::string::npos) << printed;
  }

  glm::vec3 ground(glm::vec3 direction, float distance_m) const {
    return direction * distance_m + glm::vec3(0, 0, -0.05f);
  }

  std::unique_ptr<Renderer> renderer_;
  Camera camera_;
  FrameOptions options_;
  glm::vec3 away_{0};
  float shadow_length_m_ = 0;
};

TEST_F(ShadowRender, TowerShadowFallsAwayFromTheSun) {
  const FrameResult on = renderer_->render(camera_, options_);
  options_.shadows.enabled = false;
  const FrameResult off = renderer_->render(camera_, options_);
  ASSERT_EQ(renderer_->validationMessageCount(), 0u);
  EXPECT_TRUE(hasPass(on, "shadows"));
  EXPECT_FALSE(hasPass(off, "shadows"));

  const glm::vec3 across(-away_.y, away_.x, 0);  // along the ground, perpendicular to the shadow
  const int lit = luma(off, ground(away_, 20), camera_);
  const int shadowed = luma(on, ground(away_, 20), camera_);
  std::printf("ground 20 m from the tower away from the sun: %d with shadows, %d without\n",
              shadowed, lit);
  EXPECT_LT(shadowed, lit * 0.7) << "the shadow darkens the ground away from the sun";
  EXPECT_GT(shadowed, 5) << "ambient light remains in the shadow";
  // Attached: 1 m from the wall (the tower ends 5.1 m out this way) dark too.
  EXPECT_LT(luma(on, ground(away_, 6.2f), camera_), lit * 0.7);
  // Its end: lit again beyond 40 m * cot(elevation).
  EXPECT_NEAR(luma(on, ground(away_, shadow_length_m_ + 8), camera_), lit, 3);
  // The sun side, the sides across and the roof as without shadows: no acne.
  for (const glm::vec3& d : {-away_, across, -across}) {
    for (float r : {8.0f, 20.0f, 45.0f}) {
      EXPECT_NEAR(luma(on, ground(d, r), camera_), luma(off, ground(d, r), camera_), 2)
          << "ground " << r << " m towards " << d.x << " " << d.y;
    }
  }
  EXPECT_NEAR(luma(on, {1.5f, -1.5f, 40}, camera_), luma(off, {1.5f, -1.5f, 40}, camera_), 2)
      << "roof";
}

TEST_F(ShadowRender, NoShadowPassesAtNight) {
  options_.night = 1.0f;
  const FrameResult night = renderer_->render(camera_, options_);
  EXPECT_FALSE(hasPass(night, "shadows"));
  options_.night = 0.0f;
  options_.sun_direction = {0.3f, 0.2f, -0.2f};  // below the horizon
  const FrameResult set = renderer_->render(camera_, options_);
  EXPECT_FALSE(hasPass(set, "shadows"));
  EXPECT_EQ(renderer_->validationMessageCount(), 0u);
}

}  // namespace
}  // namespace polis
