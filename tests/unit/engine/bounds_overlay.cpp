// A render module the engine does not know, added through the module registry with its one
// registration line (kRegistration) and fed through its own methods (Renderer::module<T>()):
// a debug overlay that draws the edges of bounding boxes as thin beams in the depth and colour
// passes. It must appear in draw order, shade only where its beams are, go with
// removeModule, and leave no validation message.
#include <gtest/gtest.h>

#include <array>
#include <span>
#include <string>

#include "engine/device.hpp"
#include "engine/modules/mesh_buffers.hpp"
#include "engine/render_module.hpp"
#include "engine/renderer.hpp"
#include "engine/staging.hpp"
#include "test_meshes.hpp"

namespace polis {
namespace {

struct Box {
  glm::vec3 lo, hi;
};

class BoundsOverlay final : public RenderModule {
 public:
  static constexpr ModuleRegistration kRegistration{"bounds overlay", draw_order::kOverlays};

  explicit BoundsOverlay(GpuContext& gpu)
      : gpu_(gpu), pipelines_(createCityVertexPipelines(gpu, "mesh.frag")) {}
  ~BoundsOverlay() override {
    destroyMeshBuffers(gpu_.allocator, mesh_);
    destroyPassPipelines(gpu_.device.device, pipelines_);
  }

  const char* name() const override { return "bounds overlay"; }
  uint32_t passes() const override { return kPassDepth | kPassColor; }

  // Each box's twelve edges as beams `width_m` thick, in `colour`; replaces the last boxes.
  void setBoxes(std::span<const Box> boxes, float width_m, glm::vec3 colour) {
    test::TestMesh beams;
    const glm::vec3 half(width_m / 2);
    for (const Box& box : boxes) {
      const std::array<float, 2> xs{box.lo.x, box.hi.x}, ys{box.lo.y, box.hi.y},
          zs{box.lo.z, box.hi.z};
      for (float y : ys)
        for (float z : zs)
          test::addBox(beams, glm::vec3(box.lo.x, y, z) - half, glm::vec3(box.hi.x, y, z) + half,
                       colour);
      for (float x : xs)
        for (float z : zs)
          test::addBox(beams, glm::vec3(x, box.lo.y, z) - half, glm::vec3(x, box.hi.y, z) + half,
                       colour);
      for (float x : xs)
        for (float y : ys)
          test::addBox(beams, glm::vec3(x, y, box.lo.z) - half, glm::vec3(x, y, box.hi.z) + half,
                       colour);
    }
    waitStaging(gpu_.staging, flushStaging(gpu_.staging));  // the old buffers may be copy targets
    destroyMeshBuffers(gpu_.allocator, mesh_);
    mesh_ = uploadMesh(gpu_, beams.vertices, beams.indices);
  }

  void depth(PassContext& pass) override { draw(pass); }
  void color(PassContext& pass) override { draw(pass); }

 private:
  void draw(PassContext& pass) {
    if (mesh_.index_count == 0) return;
    vkCmdBindPipeline(pass.command_buffer, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      pass.select(pipelines_));
    drawMesh(pass.command_buffer, mesh_);
  }

  GpuContext& gpu_;
  PassPipelines pipelines_;
  MeshBuffers mesh_;
};

constexpr glm::vec3 kMagenta{1.0f, 0.0f, 1.0f};

// Pixels of the overlay's colour: red and blue high, green low.
int magentaPixels(const FrameResult& frame) {
  int count = 0;
  for (std::size_t i = 0; i + 3 < frame.rgba.size(); i += 4)
    if (frame.rgba[i] > 120 && frame.rgba[i + 2] > 120 && frame.rgba[i + 1] < 60) ++count;
  return count;
}

TEST(BoundsOverlay, DrawsThroughTheRegistryAndGoesWhenRemoved) {
  auto renderer = Renderer::create({.validate = true, .gpu_name = {}});
  test::TestMesh city;
  test::addBox(city, {-5, -5, 0}, {5, 5, 10}, {0.5f, 0.45f, 0.4f});
  city.show(*renderer);
  Camera camera;
  camera.position = {8, -30, 12};
  camera.heading_deg = -10;
  camera.pitch_deg = -12;
  FrameOptions options;
  options.width = 128;
  options.height = 96;
  options.pipeline_statistics = true;

  const FrameResult plain = renderer->render(camera, options);
  EXPECT_EQ(magentaPixels(plain), 0);

  const std::array<Box, 1> boxes{Box{{-5.5f, -5.5f, 0}, {5.5f, 5.5f, 10.5f}}};
  BoundsOverlay& overlay = renderer->module<BoundsOverlay>();
  overlay.setBoxes(boxes, 0.3f, kMagenta);
  EXPECT_EQ(&renderer->module<BoundsOverlay>(), &overlay) << "one module per registration";
  const FrameResult overlaid = renderer->render(camera, options);
  const int beams = magentaPixels(overlaid);
  EXPECT_GT(beams, 150);
  // Beams cover only a thin frame: most of the box stays as it was.
  EXPECT_LT(beams, 2000);
  // Still about one shade per covered pixel: the overlay's depth went into the prepass too
  // (beams meeting at a corner share faces at equal depth, which EQUAL shades twice).
  EXPECT_LE(overlaid.color_shaded_fragments, overlaid.covered_pixels * 101 / 100);
  EXPECT_GT(overlaid.color_shaded_fragments, plain.color_shaded_fragments);

  renderer->removeModule(BoundsOverlay::kRegistration.name);
  EXPECT_EQ(renderer->findModule("bounds overlay"), nullptr);
  const FrameResult removed = renderer->render(camera, options);
  EXPECT_EQ(removed.rgba, plain.rgba);
  EXPECT_EQ(renderer->validationMessageCount(), 0u);
}

}  // namespace
}  // namespace polis
