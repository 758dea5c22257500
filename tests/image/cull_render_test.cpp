// GPU-driven culling on test scenes, Vulkan validation on: for several cameras the counts the
// cull pass read back lie between the CPU reference's (engine/frustum) for the same bounds,
// and culled frames equal --no-cull frames pixel for pixel (culling only drops what cannot be
// seen and keeps the draw order). Terrain chunks on a synthetic relief, trees' distance levels.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "apps/session.hpp"
#include "city/terrain.hpp"
#include "engine/frame_pipeline.hpp"
#include "engine/frustum.hpp"
#include "cull_support.hpp"

namespace polis {
namespace {

using namespace cull_test;

TEST(CullRender, BuildingsAndWallsMatchCpuReferenceAndNoCullImages) {
  const SourceArgs source{.scene = scenePath("streets")};
  int exit_code = 0;
  auto session = openSession(source, exit_code);
  ASSERT_TRUE(session) << "exit code " << exit_code;
  const auto view = resolveCamera(source, *session);
  ASSERT_TRUE(view);
  auto renderer = Renderer::create({.validate = true, .gpu_name = {}});
  uploadCity(*renderer, session->city);
  const CityMesh& mesh = session->city.mesh;
  ASSERT_GT(mesh.buildings.size(), 3u);

  FrameOptions options;
  options.width = 192;
  options.height = 128;
  options.lod = false;  // culling alone: levels change pixels by design
  bool some_culled = false;
  for (const Camera& camera : aroundView(*view)) {
    options.cull = true;
    const FrameResult culled = renderer->render(camera, options);
    options.cull = false;
    const FrameResult all = renderer->render(camera, options);
    EXPECT_EQ(differingPixels(culled, all), 0u) << "heading " << camera.heading_deg;

    some_culled = expectBuildingsAndWallsMatchReference(mesh, camera, options, culled) || some_culled;
    // --no-cull reports everything drawn.
    EXPECT_EQ(find(all, "walls")->drawn, find(all, "walls")->total);
  }
  EXPECT_TRUE(some_culled) << "no camera culled anything: the test would prove nothing";
  EXPECT_EQ(renderer->validationMessageCount(), 0u);
}

TEST(CullRender, TerrainChunksOnRelief) {
  const auto height = [](double x, double y) { return 8 * std::sin(x / 90) + 0.03 * y; };
  TerrainOptions terrain_options;
  terrain_options.spacing_m = 16;
  const Terrain terrain(height, 16.0, LocalBounds{{-600, -600}, {600, 600}}, terrain_options);
  const std::vector<TerrainChunk> chunks = terrain.buildChunks();
  ASSERT_GT(chunks.size(), 8u);
  auto renderer = Renderer::create({.validate = true, .gpu_name = {}});
  renderer->setGround({&chunks, nullptr});
  Camera view;
  view.position = {-20, -40, height(-20, -40) + 30};
  view.pitch_deg = -20;
  FrameOptions options;
  options.width = 160;
  options.height = 120;
  for (const Camera& camera : aroundView(view)) {
    options.cull = true;
    const FrameResult culled = renderer->render(camera, options);
    options.cull = false;
    const FrameResult all = renderer->render(camera, options);
    EXPECT_EQ(differingPixels(culled, all), 0u) << "heading " << camera.heading_deg;
    const Frustum frustum = frustumFromViewProjection(makeFrameUniforms(camera, options).view_proj);
    Reference reference;
    for (const TerrainChunk& c : chunks)
      if (!c.indices.empty()) count(reference, frustum, c.bounds_min, c.bounds_max, 1.05f);
    const CullCount* t = find(culled, "terrain chunks");
    ASSERT_TRUE(t);
    EXPECT_GE(t->drawn, reference.surely);
    EXPECT_LE(t->drawn, reference.maybe);  // the module grows chunk bounds by 1 m
    EXPECT_LT(t->drawn, t->total) << "heading " << camera.heading_deg;
  }
  EXPECT_EQ(renderer->validationMessageCount(), 0u);
}

// Instances against the CPU reference: an instance whose base point is in the frustum must be
// drawn, one whose generous box (crowns and furniture are narrower than this) is outside must
// not. Heading 72 once lost the trees at the left edge: the house's count draw read 0 and
// lavapipe applied that count to the later instanced draws (gpu_cull.hpp).
TEST(CullRender, TreesCulledAndDistantOnesSimplified) {
  const SourceArgs source{.scene = scenePath("trees")};
  int exit_code = 0;
  auto session = openSession(source, exit_code);
  ASSERT_TRUE(session) << "exit code " << exit_code;
  auto view = resolveCamera(source, *session);
  ASSERT_TRUE(view);
  auto renderer = Renderer::create({.validate = true, .gpu_name = {}});
  uploadCity(*renderer, session->city);
  FrameOptions options;
  options.width = 160;
  options.height = 120;
  options.lod = false;
  bool some_culled = false;
  for (const Camera& camera : aroundView(*view)) {
    options.cull = true;
    const FrameResult culled = renderer->render(camera, options);
    options.cull = false;
    const FrameResult all_frame = renderer->render(camera, options);
    EXPECT_EQ(differingPixels(culled, all_frame), 0u)
        << "heading " << camera.heading_deg << " pitch " << camera.pitch_deg;
    const CullCount* t = find(culled, "trees");
    ASSERT_TRUE(t);
    EXPECT_GT(t->total, 10u);
    EXPECT_EQ(t->total, session->city.trees.size() + session->city.furniture.size());
    EXPECT_EQ(t->drawn_per_level[1] + t->drawn_per_level[2], 0u) << "levels off";
    const Frustum frustum = frustumFromViewProjection(makeFrameUniforms(camera, options).view_proj);
    Reference reference;
    const auto instance = [&](glm::vec3 base, float radius_m, float height_m) {
      reference.surely += mayBeVisible(frustum, base, base);
      reference.maybe += mayBeVisible(frustum, base - glm::vec3(radius_m, radius_m, 1),
                                      base + glm::vec3(radius_m, radius_m, height_m + 1));
    };
    for (const TreeInstance& tree : session->city.trees)
      instance(tree.position, tree.height_m * std::max(tree.crown_scale, 1.0f) + 1, tree.height_m);
    for (const FurnitureInstance& f : session->city.furniture)
      instance(f.position, 3 * f.height_m + 1, f.height_m);
    EXPECT_GE(t->drawn, reference.surely) << "heading " << camera.heading_deg;
    EXPECT_LE(t->drawn, reference.maybe) << "heading " << camera.heading_deg;
    some_culled = some_culled || t->drawn < t->total;
  }
  EXPECT_TRUE(some_culled) << "no camera culled a tree: the test would prove nothing";
  // From 1.5 km away every tree is beyond both switch distances and drawn simplified.
  Camera far = *view;
  far.position.y -= 1500;
  far.position.z += 400;
  far.pitch_deg = -15;
  options.cull = true;
  options.lod = true;
  const FrameResult frame = renderer->render(far, options);
  const CullCount* t = find(frame, "trees");
  ASSERT_TRUE(t);
  EXPECT_GT(t->drawn, 0u);
  EXPECT_EQ(t->drawn_per_level[2], t->drawn);
  EXPECT_EQ(renderer->validationMessageCount(), 0u);
}

}  // namespace
}  // namespace polis
