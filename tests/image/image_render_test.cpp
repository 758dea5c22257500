// Renders hand-written scenes and Aachen on the Vulkan device (lavapipe in CI) with validation
// on, and compares them with golden PNGs.
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "apps/data_paths.hpp"
#include "apps/image_output.hpp"
#include "apps/session.hpp"
#include "golden.hpp"

namespace polis {
namespace {

namespace fs = std::filesystem;

std::string scenePath(const std::string& name) {
  return (fs::path(POLIS_TEST_DATA_DIR) / "scenes" / (name + ".toml")).string();
}

struct Rendered {
  std::unique_ptr<Session> session;
  FrameResult frame;
  uint32_t validation_messages = 0;
};

Rendered renderScene(const SourceArgs& source, uint32_t width, uint32_t height, bool prepass = true,
                     bool statistics = false) {
  Rendered r;
  int exit_code = 0;
  r.session = openSession(source, exit_code);
  EXPECT_TRUE(r.session) << "exit code " << exit_code;
  if (!r.session) return r;
  auto camera = resolveCamera(source, *r.session);
  EXPECT_TRUE(camera);
  if (!camera) return r;
  auto renderer = Renderer::create({.validate = true, .gpu_name = {}});
  renderer->setCity(r.session->city.mesh);
  FrameOptions options;
  options.width = width;
  options.height = height;
  options.prepass = prepass;
  options.pipeline_statistics = statistics;
  r.frame = renderer->render(*camera, options);
  r.validation_messages = renderer->validationMessageCount();
  return r;
}

void expectGolden(const std::string& name, Rendered& r) {
  ASSERT_EQ(r.validation_messages, 0u) << "Vulkan validation reported messages";
  ASSERT_EQ(r.frame.rgba.size(), size_t(r.frame.width) * r.frame.height * 4);
  stampAttribution(r.frame.rgba, r.frame.width, r.frame.height, kOsmAttribution);
  auto result = test::compareWithGolden(name, r.frame.rgba, r.frame.width, r.frame.height);
  EXPECT_TRUE(result.ok) << result.message;
  std::printf("%s\n", result.message.c_str());
}

TEST(ImageRender, RoofGalleryBirdsEye) {
  Rendered r = renderScene({.scene = scenePath("roof_gallery"), .view = "birdseye"}, 384, 288);
  ASSERT_TRUE(r.session);
  EXPECT_EQ(r.session->city.mesh.buildings.size(), 14u);
  EXPECT_EQ(r.session->city.stats.unknown_roof_shapes, 0u);
  EXPECT_EQ(r.session->city.stats.roof_fallbacks, 0u);
  expectGolden("roof_gallery_birdseye", r);
}

TEST(ImageRender, RoofGallerySide) {
  Rendered r = renderScene({.scene = scenePath("roof_gallery"), .view = "side"}, 384, 288);
  ASSERT_TRUE(r.session);
  expectGolden("roof_gallery_side", r);
}

TEST(ImageRender, BlockWithCourtyardPartsAndColours) {
  Rendered r = renderScene({.scene = scenePath("block")}, 384, 288);
  ASSERT_TRUE(r.session);
  // The church outline is replaced by its two parts; the courtyard block is one multipolygon.
  EXPECT_EQ(r.session->city.import.outlines_replaced_by_parts, 1u);
  EXPECT_EQ(r.session->city.mesh.buildings.size(), 8u);
  expectGolden("block_birdseye", r);
}

TEST(ImageRender, BadInputWarnsPerElementAndRendersTheRest) {
  Rendered r = renderScene({.scene = scenePath("bad_input")}, 256, 192);
  ASSERT_TRUE(r.session);
  std::string all;
  for (const auto& d : r.session->diagnostics.all()) all += d.where + ": " + d.message + "\n";
  for (const char* element : {"way 2", "way 3", "way 4", "way 5", "way 6", "way 7"})
    EXPECT_NE(all.find(element), std::string::npos) << "no warning names " << element << ":\n" << all;
  EXPECT_GE(r.session->city.mesh.buildings.size(), 4u);
  expectGolden("bad_input_birdseye", r);
}

class AachenImage : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!findDataFile("aachen.osm.pbf", fs::path(POLIS_SOURCE_DIR) / "scenes").found)
      GTEST_SKIP() << "aachen.osm.pbf not found (set POLIS_DATA)";
  }
};

TEST_F(AachenImage, DomView) {
  Rendered r = renderScene({.view = "dom"}, 320, 240);
  ASSERT_TRUE(r.session);
  EXPECT_GT(r.session->city.mesh.buildings.size(), 30000u);
  expectGolden("aachen_dom", r);
}

// The Z-prepass promise: each visible pixel is shaded once. Without it the overdraw factor is
// measured and printed. Counted by the colour shaders themselves: lavapipe's pipeline
// statistic counts fragments before the depth test, so it cannot show what the prepass saves.
TEST_F(AachenImage, PrepassShadesEachCoveredPixelOnce) {
  SourceArgs source{.view = "markt"};
  Rendered with = renderScene(source, 256, 256, true, true);
  Rendered without = renderScene(source, 256, 256, false, true);
  ASSERT_TRUE(with.session && without.session);
  ASSERT_GT(with.frame.covered_pixels, 1000u);
  const double factor_with =
      double(with.frame.color_shaded_fragments) / double(with.frame.covered_pixels);
  const double factor_without =
      double(without.frame.color_shaded_fragments) / double(without.frame.covered_pixels);
  std::printf("markt 256x256: colour-pass shading per covered pixel %.3f with prepass, %.3f without\n",
              factor_with, factor_without);
  EXPECT_LE(factor_with, 1.05);
  EXPECT_GT(factor_without, factor_with);
  EXPECT_EQ(with.validation_messages + without.validation_messages, 0u);
}

}  // namespace
}  // namespace polis
