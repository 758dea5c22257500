// Conservative detail visibility: protruding detail (balconies, cornices) whose wall lies
// outside the image still comes, so nothing pops in at the image's edge while flying. The
// reference is the same camera with a frustum twice as wide: its central quarter has the same
// pixels, and every cell it needs had its wall in the wide view.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "engine/modules/facade_module.hpp"
#include "scene/facade_shader.hpp"
#include "scene/session.hpp"
#include "engine/renderer.hpp"

namespace polis {
namespace {

namespace fs = std::filesystem;

constexpr uint32_t kWidth = 192, kHeight = 144;
constexpr double kFovDeg = 50;

struct Views {
  FrameResult with_proxies, without_proxies, wide;
  uint32_t validation_messages = 0;
};

// Two metres in front of the apartments at their second floor, looking west along the front:
// the balcony's own wall is right of the image, its railing 0.9 m out reaches into it.
Camera streetCamera() {
  Camera camera;
  camera.position = {-48.5, -2.0, 7.7};
  camera.heading_deg = 270;
  camera.pitch_deg = 0;
  camera.fov_deg = kFovDeg;
  return camera;
}

Views renderViews() {
  Views v;
  int exit_code = 0;
  const SourceArgs source{
      .scene = (fs::path(POLIS_TEST_DATA_DIR) / "scenes" / "facades.toml").string()};
  auto session = openSession(source, exit_code);
  EXPECT_TRUE(session) << "exit code " << exit_code;
  if (!session) return v;
  auto renderer = Renderer::create({.validate = true, .gpu_name = {}});
  uploadCity(*renderer, session->city);
  EXPECT_TRUE(useFacadeGrammars(*renderer, {fs::path(POLIS_SOURCE_DIR) / "grammar" / "library"},
                                {}, session->diagnostics, true));
  Camera camera = streetCamera();
  FrameOptions options;
  options.width = kWidth;
  options.height = kHeight;
  options.pipeline_statistics = true;
  v.with_proxies = renderer->render(camera, options);
  options.modules.set(FacadeFrameOptions{.detail_proxies = false});
  v.without_proxies = renderer->render(camera, options);
  options.modules.set(FacadeFrameOptions{});
  // Twice the image at the same focal length: the small image is its central quarter.
  const double half = kFovDeg * M_PI / 360.0;
  camera.fov_deg = 2.0 * std::atan(2.0 * std::tan(half)) * 180.0 / M_PI;
  options.width = 2 * kWidth;
  options.height = 2 * kHeight;
  v.wide = renderer->render(camera, options);
  v.validation_messages = renderer->validationMessageCount();
  return v;
}

// Pixels of `small` differing from the centre of `wide` by more than 10 % in a channel.
std::size_t differingPixels(const FrameResult& small, const FrameResult& wide) {
  std::size_t n = 0;
  for (uint32_t y = 0; y < kHeight; ++y)
    for (uint32_t x = 0; x < kWidth; ++x) {
      const uint8_t* a = &small.rgba[(std::size_t(y) * kWidth + x) * 4];
      const uint8_t* b =
          &wide.rgba[(std::size_t(y + kHeight / 2) * wide.width + x + kWidth / 2) * 4];
      for (int c = 0; c < 3; ++c)
        if (std::abs(int(a[c]) - int(b[c])) > 25) {
          ++n;
          break;
        }
    }
  return n;
}

TEST(FacadeProxies, ProtrudingDetailAtTheImageEdgeDoesNotPop) {
  const Views v = renderViews();
  ASSERT_EQ(v.validation_messages, 0u) << "Vulkan validation reported messages";
  ASSERT_FALSE(v.wide.rgba.empty());
  const std::size_t with = differingPixels(v.with_proxies, v.wide);
  const std::size_t without = differingPixels(v.without_proxies, v.wide);
  std::printf(
      "detail instances: %llu with proxies, %llu without; pixels missing detail: %zu with, %zu "
      "without\nproxy cost: %llu fragments, %llu grammar evaluations (walls: %llu evaluations, "
      "%llu shaded fragments)\n",
      (unsigned long long)v.with_proxies.statistic(kFacadeDetailInstances),
      (unsigned long long)v.without_proxies.statistic(kFacadeDetailInstances), with,
      without, (unsigned long long)v.with_proxies.statistic(kFacadeProxyFragments),
      (unsigned long long)v.with_proxies.statistic(kFacadeProxyEvaluations),
      (unsigned long long)v.with_proxies.statistic(kFacadeEvaluations),
      (unsigned long long)v.with_proxies.color_shaded_fragments);
  // The view must show the problem: without proxies detail is missing at the edge.
  EXPECT_GT(without, 200u);
  EXPECT_LE(with * 20, without);
  EXPECT_GT(v.with_proxies.statistic(kFacadeDetailInstances), v.without_proxies.statistic(kFacadeDetailInstances));
  EXPECT_EQ(v.without_proxies.statistic(kFacadeProxyFragments), 0u);
  EXPECT_GT(v.with_proxies.statistic(kFacadeProxyFragments), 0u);
}

}  // namespace
}  // namespace polis
