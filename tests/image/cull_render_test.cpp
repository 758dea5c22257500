// GPU-driven culling on test scenes, Vulkan validation on: for several cameras the counts the
// cull pass read back lie between the CPU reference's (engine/frustum) for the same bounds,
// and culled frames equal --no-cull frames pixel for pixel (culling only drops what cannot be
// seen and keeps the draw order). Terrain chunks on a synthetic relief, trees' distance levels.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>
#include <glm/trigonometric.hpp>

#include <gtest/gtest.h>

#include "scene/city_inputs.hpp"
#include "scene/session.hpp"
#include "city/terrain.hpp"
#include "engine/frame_pipeline.hpp"
#include "engine/frustum.hpp"
#include "cull_support.hpp"

namespace polis {
namespace {

using namespace cull_test;

TEST(CullRender, BuildingsAndWallsMatchCpuReferenceAndNoCullImages) {
  std::string error;
  auto scene = loadScene("streets", error);
  ASSERT_TRUE(scene) << error;
  auto& [session, view, renderer] = *scene;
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
  setCityGround(*renderer, chunks, nullptr);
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
  std::string error;
  auto scene = loadScene("trees", error);
  ASSERT_TRUE(scene) << error;
  auto& [session, view, renderer] = *scene;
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

// Buildings' distance levels (engine/range_lod) on every roof shape: near, nothing changes;
// from 2 km away, with a narrow lens so a pixel still spans about a metre, every building draws
// level 2 with far fewer indices, and the image stays within a few pixels of full detail.
TEST(CullRender, DistantBuildingsDrawSimplifiedRoofs) {
  std::string error;
  auto scene = loadScene("roof_gallery", error);
  ASSERT_TRUE(scene) << error;
  auto& [session, view, renderer] = *scene;
  const CityMesh& mesh = session->city.mesh;
  FrameOptions options;
  options.width = 160;
  options.height = 120;
  const FrameResult near_lod = renderer->render(*view, options);
  options.lod = false;
  const FrameResult near_full = renderer->render(*view, options);
  EXPECT_EQ(differingPixels(near_lod, near_full), 0u) << "all buildings within 600 m";
  const CullCount* b = find(near_lod, "buildings");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->drawn_per_level[0], b->drawn);
  EXPECT_EQ(b->indices_drawn, find(near_full, "buildings")->indices_drawn);

  const glm::vec3 centre = 0.5f * (mesh.bounds_min + mesh.bounds_max);
  const float extent = glm::length(glm::vec2(mesh.bounds_max - mesh.bounds_min));
  Camera far;
  far.heading_deg = 0;
  far.pitch_deg = -38;
  const double pitch = glm::radians(far.pitch_deg), distance = 2000;
  far.position = glm::dvec3(centre) - distance * glm::dvec3(0, std::cos(pitch), std::sin(pitch));
  far.fov_deg = glm::degrees(1.1 * extent / distance);
  options.width = options.height = 256;
  options.lod = true;
  const FrameResult far_lod = renderer->render(far, options);
  options.lod = false;
  const FrameResult far_full = renderer->render(far, options);
  const CullCount* simple = find(far_lod, "buildings");
  const CullCount* full = find(far_full, "buildings");
  ASSERT_TRUE(simple && full);
  EXPECT_EQ(simple->drawn, full->drawn);
  EXPECT_EQ(simple->drawn_per_level[2], simple->drawn) << "every building beyond 1500 m";
  EXPECT_LT(simple->indices_drawn, full->indices_drawn * 0.6);
  // Pixels of the buildings: their bounding boxes' screen rectangles (the ground covers the
  // rest of the image).
  const glm::mat4 view_proj = makeFrameUniforms(far, options).view_proj;
  std::vector<bool> building_pixel(options.width * options.height, false);
  for (const BuildingDraw& d : mesh.buildings) {
    glm::vec2 lo(1e9f), hi(-1e9f);
    for (int k = 0; k < 8; ++k) {
      const glm::vec3 corner((k & 1 ? d.bounds_max : d.bounds_min).x,
                             (k & 2 ? d.bounds_max : d.bounds_min).y,
                             (k & 4 ? d.bounds_max : d.bounds_min).z);
      const glm::vec4 clip = view_proj * glm::vec4(corner, 1);
      const glm::vec2 ndc = glm::vec2(clip) / clip.w;
      lo = glm::min(lo, ndc), hi = glm::max(hi, ndc);
    }
    for (uint32_t y = 0; y < options.height; ++y)
      for (uint32_t x = 0; x < options.width; ++x) {
        const glm::vec2 ndc((x + 0.5f) / options.width * 2 - 1,
                            (y + 0.5f) / options.height * 2 - 1);
        if (glm::all(glm::greaterThanEqual(ndc, lo)) && glm::all(glm::lessThanEqual(ndc, hi)))
          building_pixel[y * options.width + x] = true;
      }
  }
  const auto buildings =
      static_cast<std::size_t>(std::count(building_pixel.begin(), building_pixel.end(), true));
  std::size_t differing = 0;
  for (std::size_t i = 0; i + 3 < far_lod.rgba.size(); i += 4) {
    int d = 0;
    for (int c = 0; c < 3; ++c)
      d = std::max(d, std::abs(far_lod.rgba[i + c] - far_full.rgba[i + c]));
    differing += d > 16;
  }
  EXPECT_GT(buildings, 2000u) << "the gallery fills part of the image";
  EXPECT_LT(differing, buildings / 20) << "of " << buildings << " building pixels";
  std::printf("far view: %llu -> %llu indices, %zu of %zu building pixels differ\n",
              static_cast<unsigned long long>(full->indices_drawn),
              static_cast<unsigned long long>(simple->indices_drawn), differing, buildings);
  EXPECT_EQ(renderer->validationMessageCount(), 0u);
}

}  // namespace
}  // namespace polis
