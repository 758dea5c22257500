// A device with little memory (DeviceOptions::memory_limit_bytes): uploads beyond it fail with
// GpuMemoryExhausted naming what was being allocated, nothing of the failed upload stays
// allocated, and the renderer goes on drawing what fit.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "engine/memory.hpp"
#include "engine/modules/buildings_module.hpp"
#include "engine/renderer.hpp"
#include "test_meshes.hpp"

namespace polis {
namespace {

constexpr uint64_t kLimit = 96ull << 20;

// About 2 MiB of boxes: a row of `count` along x starting at x0.
test::TestMesh boxRow(float x0, int count) {
  test::TestMesh mesh;
  for (int i = 0; i < count; ++i) {
    const float x = x0 + 3.0f * float(i);
    test::addBox(mesh, {x, 0, 0}, {x + 2, 2, 5}, {0.5f, 0.45f, 0.4f});
  }
  return mesh;
}

TEST(MemoryLimit, UploadsBeyondTheLimitFailCleanlyAndTheRestStillDraws) {
  DeviceOptions device;
  device.validate = true;
  device.memory_limit_bytes = kLimit;
  auto renderer = Renderer::create(device);
  Camera camera;
  camera.position = {0, -60, 40};
  camera.pitch_deg = -30;
  FrameOptions options;
  options.width = 64;
  options.height = 64;
  renderer->render(camera, options);  // targets and per-frame buffers first

  BuildingsModule& buildings = renderer->module<BuildingsModule>();
  buildings.clear();
  uint64_t pieces = 0;
  std::string failure;
  for (uint64_t key = 0; key < 200 && failure.empty(); ++key) {
    const test::TestMesh row = boxRow(float(key) * 3000.0f, 1500);
    const uint64_t live_before = renderer->gpuMemory().kinds[1].live_bytes;
    try {
      buildings.setPiece(key, row.input());
      ++pieces;
    } catch (const GpuMemoryExhausted& e) {
      failure = e.what();
      // Nothing of the failed piece stays allocated.
      EXPECT_EQ(renderer->gpuMemory().kinds[1].live_bytes, live_before);
    }
  }
  ASSERT_FALSE(failure.empty()) << "the limit was never reached";
  std::printf("%llu pieces fit; then: %s\n", static_cast<unsigned long long>(pieces), failure.c_str());
  EXPECT_GT(pieces, 3u);
  EXPECT_NE(failure.find("buildings"), std::string::npos) << failure;
  EXPECT_NE(failure.find("limit"), std::string::npos) << failure;
  EXPECT_NE(failure.find("96.0 MiB"), std::string::npos) << failure;
  EXPECT_LE(renderer->gpuMemory().block_bytes, kLimit);

  // What fit is drawn; freeing a piece makes room for another.
  const FrameResult frame = renderer->render(camera, options);
  EXPECT_GT(frame.covered_pixels, 0u);
  buildings.removePiece(0);
  buildings.removePiece(1);
  renderer->finishUploads();
  renderer->render(camera, options);  // retired buffers go once a frame has passed
  EXPECT_NO_THROW(buildings.setPiece(1000, boxRow(0, 1500).input()));
  renderer->render(camera, options);
  EXPECT_EQ(renderer->validationMessageCount(), 0u);

  // The destructor reports leaks through the validation layer: none may be printed.
  ::testing::internal::CaptureStderr();
  renderer.reset();
  const std::string printed = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(printed.find("[vulkan"), std::string::npos) << printed;
}

}  // namespace
}  // namespace polis
