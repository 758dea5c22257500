// GPU culling on cities that arrive in pieces, Vulkan validation on: the parser's streamed
// tiles (replaced once the whole file is read) with grammar facades and their protruding
// detail, and baked tiles loaded by distance (`polis bake`, `--tiles`). Culled frames equal
// --no-cull frames pixel for pixel and ask for the same detail; the buildings and walls drawn
// lie between the CPU reference's counts, summed over the pieces.
#include <filesystem>

#include <gtest/gtest.h>

#include "apps/bake_command.hpp"
#include "scene/baked_city.hpp"
#include "scene/gpu_city.hpp"
#include "cull_support.hpp"
#include "engine/frame_pipeline.hpp"
#include "engine/modules/facade_module.hpp"

namespace polis {
namespace {

namespace fs = std::filesystem;
using namespace cull_test;

// The facade proxy test's close-up: two metres before the apartments' second floor looking
// west along the front, the balcony's wall right of the image, its railing reaching in.
Camera balconyCloseUp() {
  Camera camera;
  camera.position = {-48.5, -2.0, 7.7};
  camera.heading_deg = 270;
  camera.pitch_deg = 0;
  camera.fov_deg = 50;
  return camera;
}

TEST(CullStreaming, StreamedTilesWithFacadeDetailMatchNoCullAndCpuReference) {
  SourceArgs source{.scene = scenePath("facades")};
  source.tile_size_m = 30;  // several pieces, each replaced once the file is read
  auto renderer = Renderer::create({.validate = true, .gpu_name = {}});
  int exit_code = 0;
  auto session = loadCityOnGpu(*renderer, source, {.flat_facades = false, .quiet = true}, exit_code);
  ASSERT_TRUE(session) << "exit code " << exit_code;
  const CityMesh& mesh = session->city.mesh;
  std::vector<Camera> cameras{balconyCloseUp()};
  for (const char* name : {"near", "shop", "far"}) {
    source.view = name;
    const auto view = resolveCamera(source, *session);
    ASSERT_TRUE(view) << name;
    cameras.push_back(*view);
  }
  for (const Camera& c : aroundView(cameras[1])) cameras.push_back(c);

  FrameOptions options;
  options.width = 192;
  options.height = 144;
  bool some_culled = false, some_detail = false;
  for (const Camera& camera : cameras) {
    SCOPED_TRACE(testing::Message() << "camera at " << camera.position.x << ", " << camera.position.y
                                    << " heading " << camera.heading_deg);
    options.cull = true;
    const FrameResult culled = renderer->render(camera, options);
    options.cull = false;
    const FrameResult all = renderer->render(camera, options);
    EXPECT_EQ(differingPixels(culled, all), 0u);
    EXPECT_EQ(culled.statistic(kFacadeDetailInstances), all.statistic(kFacadeDetailInstances));
    some_detail = some_detail || culled.statistic(kFacadeDetailInstances) > 0;

    some_culled = expectBuildingsAndWallsMatchReference(mesh, camera, options, culled) || some_culled;
  }
  EXPECT_TRUE(some_culled) << "no camera culled anything: the test would prove nothing";
  EXPECT_TRUE(some_detail) << "no detail meshes asked for: the test would prove nothing";
  EXPECT_EQ(renderer->validationMessageCount(), 0u);
}

TEST(CullStreaming, BakedTilesMatchNoCull) {
  const fs::path dir = fs::temp_directory_path() / "polis_cull_baked_tiles";
  fs::remove_all(dir);
  BakeCommand bake;
  bake.source.scene = scenePath("lights");
  bake.source.tile_size_m = 30;
  bake.out = dir.string();
  bake.quiet = true;
  ASSERT_EQ(bake.run(), 0);

  SourceArgs source{.scene = scenePath("lights")};
  source.tiles = dir.string();
  auto renderer = Renderer::create({.validate = true, .gpu_name = {}});
  int exit_code = 0;
  auto baked = loadBakedCityOnGpu(*renderer, source, {.flat_facades = false, .quiet = true}, exit_code);
  ASSERT_TRUE(baked) << "exit code " << exit_code;
  const auto view = resolveBakedCamera(source, *baked->session, baked->manifest);
  ASSERT_TRUE(view);
  baked->loader->settle(view->position);
  ASSERT_GT(baked->loader->stats().resident, 1u);

  FrameOptions options;
  options.width = 192;
  options.height = 144;
  bool some_culled = false;
  for (const Camera& camera : aroundView(*view)) {
    options.cull = true;
    const FrameResult culled = renderer->render(camera, options);
    options.cull = false;
    const FrameResult all = renderer->render(camera, options);
    EXPECT_EQ(differingPixels(culled, all), 0u) << "heading " << camera.heading_deg;
    const CullCount* b = find(culled, "buildings");
    ASSERT_TRUE(b);
    EXPECT_GE(b->total, baked->loader->stats().resident_buildings);
    some_culled = some_culled || b->drawn < b->total;
  }
  EXPECT_TRUE(some_culled) << "no camera culled a building: the test would prove nothing";
  EXPECT_EQ(renderer->validationMessageCount(), 0u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace polis
