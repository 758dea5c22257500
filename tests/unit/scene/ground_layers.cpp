// Ground layers on terrain through the renderer: a land-use layer lying exactly on the terrain
// and a park 0.5 mm above it, triangulated unlike the terrain and each other, seen at eye
// height out to 3 km. The per-draw rank lift (a depth bias computed in mesh.vert) must make
// the upper layer win everywhere (no terrain or lower layer speckling through), identically
// with and without the prepass, shading each covered pixel once, with no validation messages.
#include <gtest/gtest.h>

#include <string>

#include "city/ground_layers.hpp"
#include "city/terrain.hpp"
#include "engine/renderer.hpp"
#include "scene/city_inputs.hpp"

namespace polis {
namespace {

double plane(double x, double y) { return 0.01 * x + 0.02 * y; }

constexpr glm::vec3 kTerrainRed{0.7f, 0.05f, 0.05f};
constexpr glm::vec3 kAreaGreen{0.05f, 0.7f, 0.05f};
constexpr glm::vec3 kParkYellow{0.7f, 0.7f, 0.05f};

// A grid of cell_m squares over [x0, x1] x [y0, y1] at `offset` above the plane, as one draw.
void addLayer(GroundMesh& mesh, GroundMaterial material, glm::vec3 colour, double x0, double x1,
              double y0, double y1, double cell_m, double offset) {
  GroundDraw draw;
  draw.layer = GroundLayer::Areas;
  draw.material = material;
  draw.first_index = static_cast<uint32_t>(mesh.indices.size());
  const int nx = static_cast<int>((x1 - x0) / cell_m), ny = static_cast<int>((y1 - y0) / cell_m);
  const auto base = static_cast<uint32_t>(mesh.vertices.size());
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const double x = x0 + (x1 - x0) * i / nx, y = y0 + (y1 - y0) * j / ny;
      CityVertex v{};
      v.position = glm::vec3(x, y, plane(x, y) + offset);
      v.normal = glm::vec3(0, 0, 1);
      v.colour = colour;
      v.facade_uv = glm::vec2(-1);
      v.building = kNoBuilding;
      mesh.vertices.push_back(v);
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const uint32_t sw = base + j * (nx + 1) + i, se = sw + 1, nw = sw + nx + 1, ne = nw + 1;
      // The other diagonal than the terrain's: no shared triangle edges anywhere.
      mesh.indices.insert(mesh.indices.end(), {sw, se, nw, se, ne, nw});
    }
  }
  draw.index_count = static_cast<uint32_t>(mesh.indices.size()) - draw.first_index;
  mesh.draws.push_back(draw);
}

struct ColumnCount {
  int terrain = 0, area = 0, park = 0;
};

// Classifies the ground pixels of the centre column by their dominant colour.
ColumnCount centreColumn(const FrameResult& frame) {
  ColumnCount c;
  const uint32_t x = frame.width / 2;
  for (uint32_t y = 0; y < frame.height; ++y) {
    const uint8_t* p = &frame.rgba[(size_t(y) * frame.width + x) * 4];
    const int r = p[0], g = p[1], b = p[2];
    if (b > r && b > g) continue;  // sky (or haze-dominated horizon)
    if (r > g + 40) ++c.terrain;
    else if (g > r + 40) ++c.area;
    else ++c.park;
  }
  return c;
}

class GroundLayersOnTerrain : public ::testing::Test {
 protected:
  void SetUp() override {
    TerrainOptions options;
    options.spacing_m = 32;
    const Terrain terrain(plane, 32.0, LocalBounds{{-160, -160}, {160, 3200}}, options);
    chunks_ = terrain.buildChunks();
    for (TerrainChunk& chunk : chunks_)
      for (CityVertex& v : chunk.vertices) v.colour = kTerrainRed;
    addLayer(layers_, GroundMaterial::Residential, kAreaGreen, -60, 60, -20, 3150, 25, 0.0);
    addLayer(layers_, GroundMaterial::Park, kParkYellow, -20, 20, -20, 3150, 30,
             kAreaPriorityStepZ);
    layers_.bounds_min = glm::vec3(-60, -20, 0);
    layers_.bounds_max = glm::vec3(60, 3150, 70);
    renderer_ = Renderer::create({.validate = true, .gpu_name = {}});
    setCityGround(*renderer_, chunks_, &layers_);
  }

  FrameResult render(double camera_x, bool prepass) {
    Camera camera;
    camera.position = {camera_x, 0, plane(camera_x, 0) + 1.7};
    camera.heading_deg = 0;
    camera.pitch_deg = -1;
    camera.fov_deg = 50;
    FrameOptions options;
    options.width = 96;
    options.height = 160;
    options.prepass = prepass;
    options.pipeline_statistics = true;
    return renderer_->render(camera, options);
  }

  std::vector<TerrainChunk> chunks_;
  GroundMesh layers_;
  std::unique_ptr<Renderer> renderer_;
};

TEST_F(GroundLayersOnTerrain, UpperLayersWinAtEveryDistance) {
  for (bool prepass : {true, false}) {
    // Down the park's middle: park over land use over terrain, out to 3 km.
    const ColumnCount park = centreColumn(render(0, prepass));
    EXPECT_GT(park.park, 60) << "prepass " << prepass;
    EXPECT_EQ(park.area, 0) << "land use shows through the park, prepass " << prepass;
    EXPECT_EQ(park.terrain, 0) << "terrain shows through the park, prepass " << prepass;
    // Down the land use beside it: land use lying exactly on the terrain.
    const ColumnCount area = centreColumn(render(40, prepass));
    EXPECT_GT(area.area, 60) << "prepass " << prepass;
    EXPECT_EQ(area.terrain, 0) << "terrain shows through the land use, prepass " << prepass;
  }
  EXPECT_EQ(renderer_->validationMessageCount(), 0u);
}

TEST_F(GroundLayersOnTerrain, LiftIsTheSameInBothPassesSoEachPixelIsShadedOnce) {
  const FrameResult with = render(0, true);
  const FrameResult without = render(0, false);
  ASSERT_GT(with.covered_pixels, 5000u);
  EXPECT_EQ(with.color_shaded_fragments, with.covered_pixels);
  EXPECT_GT(without.color_shaded_fragments, with.color_shaded_fragments);
  EXPECT_EQ(with.rgba, without.rgba);
  EXPECT_EQ(renderer_->validationMessageCount(), 0u);
}

}  // namespace
}  // namespace polis
