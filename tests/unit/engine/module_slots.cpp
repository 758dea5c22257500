// The engine's own modules reached by type (Renderer::module<T>()): an empty one changes no
// frame, each replaces only its own content, and the flat ground follows what it is told to
// cover, rebuilt when a frame needs it.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "engine/modules/ground_module.hpp"
#include "engine/modules/instanced_module.hpp"
#include "engine/modules/terrain_module.hpp"
#include "engine/renderer.hpp"
#include "test_meshes.hpp"

namespace polis {
namespace {

class ModuleSlots : public ::testing::Test {
 protected:
  void SetUp() override {
    DeviceOptions device;
    device.validate = true;
    renderer_ = Renderer::create(device);
    test::addBox(boxes_, {-5, -5, 0}, {5, 5, 10}, {0.5f, 0.45f, 0.4f});
    camera_.position = {0, -40, 30};
    camera_.pitch_deg = -35;
    options_.width = 96;
    options_.height = 96;
  }
  void TearDown() override { EXPECT_EQ(renderer_->validationMessageCount(), 0u); }

  const CullCount* culled(const FrameResult& frame, const std::string& name) const {
    auto it = std::find_if(frame.culling.begin(), frame.culling.end(),
                           [&](const CullCount& c) { return c.name == name; });
    return it == frame.culling.end() ? nullptr : &*it;
  }

  std::unique_ptr<Renderer> renderer_;
  test::TestMesh boxes_;
  Camera camera_;
  FrameOptions options_;
};

TEST_F(ModuleSlots, EmptyModulesChangeNoFrame) {
  boxes_.show(*renderer_);
  const FrameResult before = renderer_->render(camera_, options_);
  renderer_->module<TerrainModule>();
  renderer_->module<InstancesModule>().set({});
  const FrameResult after = renderer_->render(camera_, options_);
  EXPECT_TRUE(renderer_->module<TerrainModule>().empty());
  EXPECT_TRUE(renderer_->module<InstancesModule>().empty());
  EXPECT_EQ(before.rgba, after.rgba);
  ASSERT_EQ(before.culling.size(), after.culling.size());
  ASSERT_EQ(before.timings.size(), after.timings.size());
  for (size_t i = 0; i < before.timings.size(); ++i)
    EXPECT_EQ(before.timings[i].name, after.timings[i].name);
}

TEST_F(ModuleSlots, FlatGroundCoversWhatItIsToldAtTheNextFrame) {
  // Looking straight down from 50 m: nothing but the ground quad can cover the image.
  camera_.position = {0, 0, 50};
  camera_.pitch_deg = -89;
  EXPECT_EQ(renderer_->render(camera_, options_).covered_pixels, 0u);
  // Far away: the quad reaches at least kGroundMarginM past its box, so 3 km off it is not
  // under the camera until the box grows towards it.
  renderer_->module<FlatGroundModule>().cover({0, 0, 0}, {0, 0, 0});
  camera_.position = {6000, 0, 50};
  EXPECT_EQ(renderer_->render(camera_, options_).covered_pixels, 0u);
  renderer_->module<FlatGroundModule>().cover({0, 0, 0}, {5000, 10, 0});
  EXPECT_EQ(renderer_->render(camera_, options_).covered_pixels, 96u * 96u);
  renderer_->removeModule(FlatGroundModule::kRegistration.name);
  EXPECT_EQ(renderer_->render(camera_, options_).covered_pixels, 0u);
}

TEST_F(ModuleSlots, EachModuleReplacesOnlyItsOwnContent) {
  boxes_.show(*renderer_);
  // A 2 x 2 chunk relief south of the box: two chunks, each one object.
  std::vector<MeshVertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<MeshRange> chunks;
  for (int c = 0; c < 2; ++c) {
    const float x0 = -20.0f + 20.0f * float(c), x1 = x0 + 20.0f;
    const auto base = static_cast<uint32_t>(vertices.size());
    for (glm::vec2 p : std::array<glm::vec2, 4>{{{x0, -30}, {x1, -30}, {x1, -10}, {x0, -10}}})
      vertices.push_back({{p.x, p.y, 0.0f}, {0, 0, 1}, {0.3f, 0.5f, 0.2f}, {0, 0}, kNoObject});
    chunks.push_back({static_cast<uint32_t>(indices.size()), 6});
    for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) indices.push_back(base + i);
  }
  renderer_->module<TerrainModule>().set({vertices, indices, chunks});
  const FrameResult with_terrain = renderer_->render(camera_, options_);
  const CullCount* terrain = culled(with_terrain, "terrain chunks");
  ASSERT_NE(terrain, nullptr);
  EXPECT_EQ(terrain->total, 2u);
  const CullCount* buildings = culled(with_terrain, "buildings");
  ASSERT_NE(buildings, nullptr);
  EXPECT_EQ(buildings->total, 1u);

  // New buildings leave the terrain as it was.
  test::TestMesh two;
  test::addBox(two, {-5, -5, 0}, {5, 5, 10}, {0.5f, 0.45f, 0.4f});
  test::addBox(two, {10, -5, 0}, {15, 5, 6}, {0.5f, 0.45f, 0.4f});
  renderer_->module<BuildingsModule>().clear();
  renderer_->module<BuildingsModule>().append(two.input());
  const FrameResult rebuilt = renderer_->render(camera_, options_);
  ASSERT_NE(culled(rebuilt, "terrain chunks"), nullptr);
  EXPECT_EQ(culled(rebuilt, "terrain chunks")->total, 2u);
  EXPECT_EQ(culled(rebuilt, "buildings")->total, 2u);
}

}  // namespace
}  // namespace polis
