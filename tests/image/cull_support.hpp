#pragma once
// Helpers of the culling image tests: a scene loaded onto a validating renderer, the CPU
// frustum reference for bounds, the turned cameras, and pixel comparison of culled against
// unculled frames.
#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/common.hpp>

#include "scene/session.hpp"
#include "engine/frame_pipeline.hpp"
#include "engine/frustum.hpp"
#include "engine/renderer.hpp"

namespace polis::cull_test {

// Bounds margin the modules add (0.25 m) plus float error, and a tolerance inside.
constexpr float kGrowM = 0.3f;
constexpr float kShrinkM = 0.01f;

inline std::string scenePath(const std::string& name) {
  return (std::filesystem::path(POLIS_TEST_DATA_DIR) / "scenes" / (name + ".toml")).string();
}

// A test scene opened, its view resolved and its city uploaded to a renderer with validation.
struct LoadedScene {
  std::unique_ptr<Session> session;
  std::optional<Camera> view;
  std::unique_ptr<Renderer> renderer;
};

// Empty, with `error` saying why, when the scene does not open or has no view.
inline std::optional<LoadedScene> loadScene(const std::string& name, std::string& error) {
  const SourceArgs source{.scene = scenePath(name)};
  int exit_code = 0;
  LoadedScene scene;
  scene.session = openSession(source, exit_code);
  if (!scene.session) {
    error = name + ": exit code " + std::to_string(exit_code);
    return std::nullopt;
  }
  scene.view = resolveCamera(source, *scene.session);
  if (!scene.view) {
    error = name + ": no view";
    return std::nullopt;
  }
  scene.renderer = Renderer::create({.validate = true, .gpu_name = {}});
  uploadCity(*scene.renderer, scene.session->city);
  return scene;
}

inline const CullCount* find(const FrameResult& frame, const std::string& name) {
  for (const CullCount& c : frame.culling)
    if (c.name == name) return &c;
  return nullptr;
}

struct Reference {
  uint32_t surely = 0, maybe = 0;  // inside with bounds shrunk / grown
};

inline void count(Reference& r, const Frustum& f, glm::vec3 lo, glm::vec3 hi, float grow_m = kGrowM) {
  r.surely += mayBeVisible(f, lo + glm::vec3(kShrinkM), hi - glm::vec3(kShrinkM));
  r.maybe += mayBeVisible(f, lo - glm::vec3(grow_m), hi + glm::vec3(grow_m));
}

// The scene's view turned around and tilted: some cameras see most of it, some little.
inline std::vector<Camera> aroundView(const Camera& view) {
  std::vector<Camera> cameras;
  for (int i = 0; i < 5; ++i) {
    Camera c = view;
    c.heading_deg = view.heading_deg + 72.0 * i;
    c.pitch_deg = i == 3 ? -80 : view.pitch_deg;
    c.fov_deg = i == 4 ? 25 : view.fov_deg;
    cameras.push_back(c);
  }
  return cameras;
}

inline std::size_t differingPixels(const FrameResult& a, const FrameResult& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 3 < a.rgba.size() && i + 3 < b.rgba.size(); i += 4)
    n += !std::equal(&a.rgba[i], &a.rgba[i] + 4, &b.rgba[i]);
  return n + (a.rgba.size() != b.rgba.size());
}

// The culled frame's building and wall counts lie between what the CPU reference surely keeps
// and what it may keep for this camera. Returns whether the frame culled anything of either.
inline bool expectBuildingsAndWallsMatchReference(const CityMesh& mesh, const Camera& camera,
                                                  const FrameOptions& options, const FrameResult& culled) {
  const Frustum frustum = frustumFromViewProjection(makeFrameUniforms(camera, options).view_proj);
  Reference buildings, walls;
  for (const BuildingDraw& b : mesh.buildings)
    if (b.index_count > 0) count(buildings, frustum, b.bounds_min, b.bounds_max);
  for (const FacadeFrame& f : mesh.facades)
    count(walls, frustum, glm::min(f.start_base, f.end_top), glm::max(f.start_base, f.end_top));
  const CullCount* b = find(culled, "buildings");
  const CullCount* w = find(culled, "walls");
  EXPECT_TRUE(b && w);
  if (!b || !w) return false;
  EXPECT_EQ(w->total, mesh.facades.size());
  // One object per building, plus one per stretch of indices outside every building.
  EXPECT_GE(b->total, mesh.buildings.size());
  EXPECT_GE(b->drawn, buildings.surely) << "heading " << camera.heading_deg;
  EXPECT_LE(b->drawn, buildings.maybe + (b->total - mesh.buildings.size()));
  EXPECT_GE(w->drawn, walls.surely) << "heading " << camera.heading_deg;
  EXPECT_LE(w->drawn, walls.maybe);
  return b->drawn < b->total && w->drawn < w->total;
}

}  // namespace polis::cull_test
