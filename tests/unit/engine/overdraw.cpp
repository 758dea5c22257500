// Evidence for the depth prepass: 20 slabs in a row, seen end-on and drawn back to front (the
// worst order). With the prepass each covered pixel is shaded about once; without it every slab
// is shaded where it is in view, so the colour pass shades many pixels several times.
#include <gtest/gtest.h>

#include <cstdio>

#include "engine/renderer.hpp"
#include "test_meshes.hpp"

namespace polis {
namespace {

test::TestMesh slabRow() {
  test::TestMesh mesh;
  constexpr int kSlabs = 20;
  for (int i = kSlabs - 1; i >= 0; --i) {  // farthest first
    const float y = 2.0f * float(i);
    test::addBox(mesh, {-10, y, 0}, {10, y + 1, 12}, {0.55f, 0.5f, 0.45f});
  }
  return mesh;
}

TEST(Overdraw, PrepassShadesEachCoveredPixelOnce) {
  DeviceOptions device_options;
  device_options.validate = true;
  auto renderer = Renderer::create(device_options);
  slabRow().show(*renderer);

  Camera camera;
  camera.position = {0, -15, 6};
  camera.heading_deg = 0;
  camera.pitch_deg = 0;
  FrameOptions options;
  options.width = 256;
  options.height = 256;
  options.pipeline_statistics = true;

  // Warm-up: lavapipe compiles pipeline variants at first use, which would land in the timings.
  renderer->render(camera, options);
  options.prepass = false;
  renderer->render(camera, options);

  options.prepass = true;
  const FrameResult prepass = renderer->render(camera, options);
  options.prepass = false;
  const FrameResult single = renderer->render(camera, options);

  ASSERT_GT(prepass.covered_pixels, 0u);
  EXPECT_EQ(prepass.covered_pixels, single.covered_pixels);
  const double covered = double(prepass.covered_pixels);
  // Shaded fragments (counted in the shaders) per covered pixel: the overdraw factor.
  const double prepass_factor = double(prepass.color_shaded_fragments) / covered;
  const double single_factor = double(single.color_shaded_fragments) / covered;
  // The pipeline statistic: on hardware it usually matches the shaded count; lavapipe counts
  // every rasterised fragment before the depth test, so there it equals the raw overdraw.
  const double prepass_statistic = double(prepass.color_fragment_invocations) / covered;
  const double single_statistic = double(single.color_fragment_invocations) / covered;
  std::printf("covered pixels %llu of %u\n",
              static_cast<unsigned long long>(prepass.covered_pixels),
              options.width * options.height);
  std::printf(
      "with prepass:    shaded %.3f per covered pixel (statistic: depth pass %.3f, colour pass "
      "%.3f)\n",
      prepass_factor, double(prepass.depth_fragment_invocations) / covered, prepass_statistic);
  std::printf("without prepass: shaded %.3f per covered pixel (statistic: colour pass %.3f)\n",
              single_factor, single_statistic);
  for (const FrameResult* frame : {&prepass, &single})
    for (const PassTiming& timing : frame->timings)
      std::printf("  %s %s %.3f ms\n", frame == &prepass ? "prepass" : "single ",
                  timing.name.c_str(), timing.ms);

  EXPECT_LE(prepass_factor, 1.05);
  EXPECT_GE(prepass_factor, 0.95) << "every covered pixel is shaded";
  EXPECT_GT(single_factor, 1.5);
  // Whatever a device counts, it runs the shader at least for the fragments that were shaded.
  EXPECT_GE(prepass.color_fragment_invocations, prepass.color_shaded_fragments);
  EXPECT_GE(single.color_fragment_invocations, single.color_shaded_fragments);
  EXPECT_EQ(prepass.rgba, single.rgba) << "both modes must produce the same image";
  EXPECT_EQ(renderer->validationMessageCount(), 0u);
}

}  // namespace
}  // namespace polis
