// One box on the ground at 128x128: geometry in the centre, sky at the top, lit as expected,
// the same image with and without the depth prepass, and no validation messages.
#include <gtest/gtest.h>

#include <cstdio>
#include <glm/geometric.hpp>
#include <string>

#include "engine/renderer.hpp"
#include "engine/scene_look.hpp"
#include "engine/tonemap.hpp"
#include "test_meshes.hpp"

namespace polis {
namespace {

constexpr glm::vec3 kAlbedo{0.5f, 0.45f, 0.4f};

struct Pixel {
  int r, g, b, a;
};

Pixel pixelAt(const FrameResult& frame, uint32_t x, uint32_t y) {
  const uint8_t* p = &frame.rgba[(size_t(y) * frame.width + x) * 4];
  return {p[0], p[1], p[2], p[3]};
}

bool near(const Pixel& pixel, glm::vec3 linear, int tolerance) {
  return std::abs(pixel.r - test::srgbByte(linear.r)) <= tolerance &&
         std::abs(pixel.g - test::srgbByte(linear.g)) <= tolerance &&
         std::abs(pixel.b - test::srgbByte(linear.b)) <= tolerance;
}

class RenderBox : public ::testing::Test {
 protected:
  void SetUp() override {
    DeviceOptions options;
    options.validate = true;
    renderer_ = Renderer::create(options);
    test::TestMesh mesh;
    test::addBox(mesh, {-5, -5, 0}, {5, 5, 10}, kAlbedo);
    mesh.show(*renderer_);
    camera_.position = {0, -30, 5};
    camera_.heading_deg = 0;  // north, at the box's south (-y) face
    camera_.pitch_deg = 0;
    frame_options_.width = 128;
    frame_options_.height = 128;
    frame_options_.pipeline_statistics = true;
  }
  void TearDown() override {
    // Object leaks are reported while the device is destroyed, after the count can be read:
    // the messenger prints every message, so the destructor must print nothing.
    ::testing::internal::CaptureStderr();
    renderer_.reset();
    const std::string printed = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(printed.find("[vulkan"), std::string::npos) << printed;
  }

  std::unique_ptr<Renderer> renderer_;
  Camera camera_;
  FrameOptions frame_options_;
};

TEST_F(RenderBox, CentreIsTheLitBoxTopIsSky) {
  const FrameResult frame = renderer_->render(camera_, frame_options_);
  ASSERT_EQ(frame.width, 128u);
  ASSERT_EQ(frame.rgba.size(), 128u * 128u * 4u);

  const Pixel top = pixelAt(frame, 64, 0);
  // The clear colour is mapped like every shaded pixel (its blue is past the shoulder).
  EXPECT_TRUE(near(top, tonemap(kSkyColour), 1)) << "top " << top.r << " " << top.g << " " << top.b;
  EXPECT_EQ(top.a, 255);

  // The south face: Lambert sun + hemisphere ambient (horizontal normal: halfway sky/ground).
  const glm::vec3 sun = glm::normalize(frame_options_.sun_direction);
  const float lambert = glm::max(glm::dot(glm::vec3(0, -1, 0), sun), 0.0f);
  const glm::vec3 ambient = 0.5f * (kAmbientSky + kAmbientGround);
  const glm::vec3 expected = kAlbedo * (kSunColour * lambert + ambient);
  const Pixel centre = pixelAt(frame, 64, 64);
  EXPECT_FALSE(near(centre, kSkyColour, 8));
  EXPECT_TRUE(near(centre, expected, 4))
      << "centre " << centre.r << " " << centre.g << " " << centre.b << ", expected about "
      << int(test::srgbByte(expected.r)) << " " << int(test::srgbByte(expected.g)) << " "
      << int(test::srgbByte(expected.b));

  const Pixel bottom = pixelAt(frame, 64, 127);  // 30 degrees down from 5 m: ground before the box
  EXPECT_FALSE(near(bottom, kSkyColour, 8));

  EXPECT_GT(frame.covered_pixels, 128u * 128u / 4);
  EXPECT_LT(frame.covered_pixels, 128u * 128u);
  EXPECT_EQ(renderer_->validationMessageCount(), 0u);
}

TEST_F(RenderBox, PrepassAndSinglePassGiveTheSameImage) {
  const FrameResult with_prepass = renderer_->render(camera_, frame_options_);
  frame_options_.prepass = false;
  const FrameResult single_pass = renderer_->render(camera_, frame_options_);
  ASSERT_EQ(with_prepass.rgba.size(), single_pass.rgba.size());
  size_t differing = 0;
  for (size_t i = 0; i < with_prepass.rgba.size(); ++i)
    differing += with_prepass.rgba[i] != single_pass.rgba[i];
  // EQUAL only passes where the prepass produced bit-identical depth.
  EXPECT_EQ(differing, 0u);
  EXPECT_EQ(with_prepass.covered_pixels, single_pass.covered_pixels);
  EXPECT_EQ(renderer_->validationMessageCount(), 0u);
}

TEST_F(RenderBox, ReportsPassTimingsAndResizes) {
  const FrameResult frame = renderer_->render(camera_, frame_options_);
  // The light cluster build (clustered lights, the default), the sun's shadow cascades, then
  // the passes, then the frame.
  ASSERT_EQ(frame.timings.size(), 5u);
  EXPECT_EQ(frame.timings[0].name, "clusters");
  EXPECT_EQ(frame.timings[1].name, "shadows");
  EXPECT_EQ(frame.timings[2].name, "depth");
  EXPECT_EQ(frame.timings[3].name, "color");
  EXPECT_EQ(frame.timings[4].name, "total");
  for (const PassTiming& timing : frame.timings) {
    if (timing.name != "clusters") {
      EXPECT_GT(timing.ms, 0.0) << timing.name;
    }
    EXPECT_GE(timing.ms, 0.0) << timing.name;
    std::printf("%s: %.3f ms\n", timing.name.c_str(), timing.ms);
  }
  EXPECT_GE(frame.timings[4].ms, frame.timings[3].ms);
  EXPECT_GT(frame.color_fragment_invocations, 0u);
  EXPECT_EQ(frame.color_shaded_fragments, frame.covered_pixels)
      << "prepass: each covered pixel shaded once";

  frame_options_.width = 200;
  frame_options_.height = 100;
  const FrameResult resized = renderer_->render(camera_, frame_options_);
  EXPECT_EQ(resized.width, 200u);
  EXPECT_EQ(resized.rgba.size(), 200u * 100u * 4u);
  EXPECT_FALSE(near(pixelAt(resized, 100, 50), kSkyColour, 8));
  EXPECT_EQ(renderer_->validationMessageCount(), 0u);
}

TEST_F(RenderBox, ReplacingTheCityKeepsRendering) {
  test::TestMesh empty;
  empty.show(*renderer_);
  const FrameResult frame = renderer_->render(camera_, frame_options_);
  EXPECT_FALSE(near(pixelAt(frame, 64, 127), kSkyColour, 8)) << "ground still there";
  EXPECT_TRUE(near(pixelAt(frame, 64, 60), tonemap(kSkyColour), 2))
      << "box gone: sky just above the horizon";
  EXPECT_EQ(renderer_->validationMessageCount(), 0u);
}

}  // namespace
}  // namespace polis
