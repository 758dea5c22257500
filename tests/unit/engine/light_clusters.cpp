// Clustered Forward+: the GPU's light lists against a CPU reference of the same cluster math
// (engine/cluster_math), and the light switch.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include <glm/geometric.hpp>

#include "engine/cluster_math.hpp"
#include "engine/frame_pipeline.hpp"
#include "engine/light_clusters.hpp"
#include "engine/renderer.hpp"
#include "test_meshes.hpp"

namespace polis {
namespace {

std::vector<Light> scatteredLights(std::size_t n, uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> xy(-120, 120), z(0.5f, 12), range(2, 40), unit(0, 1);
  std::vector<Light> lights;
  for (std::size_t i = 0; i < n; ++i) {
    Light light;
    light.position = {xy(random), xy(random), z(random)};
    light.range_m = range(random);
    // A few huge ones cover many clusters, some lights stand behind the camera.
    if (i % 50 == 0) light.range_m = 150;
    if (unit(random) < 0.5f) light.spot_outer_deg = 60, light.spot_inner_deg = 30;
    lights.push_back(light);
  }
  return lights;
}

class LightClustersTest : public ::testing::Test {
 protected:
  void SetUp() override {
    renderer_ = Renderer::create({.validate = true, .gpu_name = {}});
    test::TestMesh mesh;
    test::addBox(mesh, {-5, -5, 0}, {5, 5, 10}, {0.5f, 0.5f, 0.5f});
    mesh.show(*renderer_);
    camera_.position = {0, -60, 15};
    camera_.heading_deg = 10;
    camera_.pitch_deg = -12;
    camera_.fov_deg = 60;
    options_.width = 192;
    options_.height = 108;
    options_.night = 1;
    options_.read_clusters = true;
  }
  void TearDown() override {
    EXPECT_EQ(renderer_->validationMessageCount(), 0u);
    ::testing::internal::CaptureStderr();
    renderer_.reset();
    ::testing::internal::GetCapturedStderr();
  }

  // Every light the reference finds touching a cluster (with a hair less radius, so float
  // rounding at an exact touch does not count) must be in the GPU's list, and the GPU lists
  // nothing the reference with a hair more radius rejects.
  void expectListsMatchReference(const std::vector<Light>& lights) {
    renderer_->setLights({}, {}, lights);
    const FrameResult frame = renderer_->render(camera_, options_);
    ASSERT_EQ(frame.lights_on, lights.size());
    const ClusterReadback& got = frame.clusters;
    const ClusterGrid& grid = options_.clusters;
    const uint32_t clusters = grid.tiles_x * grid.tiles_y * grid.slices;
    ASSERT_EQ(got.counts.size(), clusters);
    ASSERT_EQ(got.overflowed, 0u) << "raise max_lights_per_cluster for this test";

    const gpu::FrameUniforms uniforms = makeFrameUniforms(camera_, options_);
    std::vector<gpu::GpuLight> gpu_lights;
    for (const Light& l : lights) gpu_lights.push_back(toGpuLight(l));
    const auto inner = referenceClusterLists(uniforms, gpu_lights, 0.999f);
    const auto outer = referenceClusterLists(uniforms, gpu_lights, 1.001f);
    std::size_t missing = 0, extra = 0, listed = 0, touching = 0;
    for (uint32_t c = 0; c < clusters; ++c) {
      const uint32_t* first = got.indices.data() + std::size_t(c) * grid.max_lights_per_cluster;
      const std::set<uint32_t> gpu(first, first + got.counts[c]);
      ASSERT_EQ(gpu.size(), got.counts[c]) << "a light listed twice in cluster " << c;
      listed += gpu.size();
      touching += inner[c].size();
      for (uint32_t light : inner[c]) missing += gpu.count(light) == 0;
      const std::set<uint32_t> allowed(outer[c].begin(), outer[c].end());
      for (uint32_t light : gpu) extra += allowed.count(light) == 0;
    }
    EXPECT_EQ(missing, 0u) << "of " << touching << " light-cluster pairs";
    // Independent of the boxes: points inside a light's range must find the light in the
    // list of the cluster they fall in, which is what a fragment there reads.
    std::mt19937 random(11);
    std::uniform_real_distribution<float> unit(-1, 1);
    std::size_t samples = 0, unlisted = 0;
    for (uint32_t i = 0; i < lights.size(); ++i)
      for (int k = 0; k < 200; ++k) {
        glm::vec3 offset(unit(random), unit(random), unit(random));
        if (glm::dot(offset, offset) > 0.98f) continue;
        uint32_t c = 0;
        if (!clusterOfPoint(uniforms, lights[i].position + offset * lights[i].range_m, 0.01f, c)) continue;
        ++samples;
        const uint32_t* first = got.indices.data() + std::size_t(c) * grid.max_lights_per_cluster;
        unlisted += std::find(first, first + got.counts[c], i) == first + got.counts[c];
      }
    EXPECT_EQ(unlisted, 0u) << "of " << samples << " points within range";
    EXPECT_GT(samples, lights.size() * 10);
    EXPECT_EQ(extra, 0u) << "of " << listed << " listed";
    EXPECT_GT(touching, lights.size()) << "the test should touch many clusters";
  }

  std::unique_ptr<Renderer> renderer_;
  Camera camera_;
  FrameOptions options_;
};

TEST_F(LightClustersTest, DefaultGridListsEveryTouchingLight) {
  options_.clusters.max_lights_per_cluster = 512;
  expectListsMatchReference(scatteredLights(600, 1));
}

TEST_F(LightClustersTest, OtherGridsAndLookingDown) {
  options_.clusters = {8, 6, 12, 512, 800};
  camera_.pitch_deg = -60;
  camera_.position.z = 80;
  expectListsMatchReference(scatteredLights(300, 2));
}

TEST_F(LightClustersTest, OverflowIsCounted) {
  options_.clusters.max_lights_per_cluster = 4;
  std::vector<Light> lights;
  for (int i = 0; i < 20; ++i) {
    Light l;
    l.position = {float(i) * 0.1f, -40, 10};
    l.range_m = 8;
    lights.push_back(l);
  }
  renderer_->setLights({}, {}, lights);
  const FrameResult frame = renderer_->render(camera_, options_);
  EXPECT_GT(frame.clusters.overflowed, 0u);
  EXPECT_EQ(*std::max_element(frame.clusters.counts.begin(), frame.clusters.counts.end()), 20u);
}

TEST_F(LightClustersTest, TheSwitchDecidesWhichLightsShine) {
  Light lamp;
  lamp.position = {0, -20, 6};
  const std::vector<Light> lights{lamp, lamp, lamp};
  // Light i shines from night >= i / 4 on, and the last only before 20:00 on weekdays.
  std::vector<std::size_t> asked;
  renderer_->setLights(lights, [&](std::size_t i, float night, float hour, int weekday) {
    asked.push_back(i);
    if (night < float(i) / 4) return false;
    return i < 2 || (hour < 20 && weekday < 5);
  });
  options_.read_clusters = false;
  options_.night = 0;
  EXPECT_EQ(renderer_->render(camera_, options_).lights_on, 1u);
  EXPECT_EQ(asked.size(), 3u);
  EXPECT_EQ(renderer_->render(camera_, options_).lights_on, 1u);
  EXPECT_EQ(asked.size(), 3u);  // nothing changed: the switch is not asked again
  options_.night = 1;
  options_.local_hour = 19;
  options_.weekday = 2;
  EXPECT_EQ(renderer_->render(camera_, options_).lights_on, 3u);
  options_.local_hour = 21;
  EXPECT_EQ(renderer_->render(camera_, options_).lights_on, 2u);
  options_.lights = LightMode::Off;
  EXPECT_EQ(renderer_->render(camera_, options_).lights_on, 0u);
}

}  // namespace
}  // namespace polis
