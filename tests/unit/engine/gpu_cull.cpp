// GPU-driven culling (engine/gpu_cull) against the CPU reference of engine/frustum: random boxes
// around several cameras, the compacted output read back from the GPU. Nothing the reference
// keeps is dropped, nothing it rejects is drawn, the output keeps the objects' order, and
// distance levels follow the switch distances.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <span>
#include <vector>

#include <glm/geometric.hpp>

#include "engine/barriers.hpp"
#include "engine/frame_pipeline.hpp"
#include "engine/frustum.hpp"
#include "engine/gpu_cull.hpp"
#include "engine/render_module.hpp"
#include "engine/vk_check.hpp"
#include "engine/vulkan_context.hpp"

namespace polis {
namespace {

// Boxes closer than this to a plane are left to either side: float against double.
constexpr float kToleranceM = 0.01f;

struct Box {
  glm::vec3 lo, hi;
};

std::vector<Box> randomBoxes(std::size_t n, uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> xy(-400, 400), z(0, 40), size(0.2f, 25);
  std::vector<Box> boxes;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec3 lo(xy(random), xy(random), z(random));
    boxes.push_back({lo, lo + glm::vec3(size(random), size(random), size(random))});
  }
  return boxes;
}

float distanceToBox(const Box& b, glm::vec3 eye) {
  return glm::length(glm::max(glm::max(b.lo - eye, eye - b.hi), glm::vec3(0)));
}

class GpuCullTest : public ::testing::Test {
 protected:
  void SetUp() override {
    context_ = createVulkanContext({.validate = true, .gpu_name = {}});
    gpu_ = std::make_unique<GpuContext>(GpuContext{context_->device, context_->allocator,
                                                   context_->staging, VK_NULL_HANDLE, VK_NULL_HANDLE, {},
                                                   VK_FORMAT_UNDEFINED, VK_FORMAT_UNDEFINED});
    pipeline_ = createCullPipeline(context_->device.device);
    VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool.queueFamilyIndex = context_->device.queue_family;
    VK_CHECK(vkCreateCommandPool(context_->device.device, &pool, nullptr, &pool_));
  }
  void TearDown() override {
    vkDestroyCommandPool(context_->device.device, pool_, nullptr);
    destroyCullPipeline(context_->device.device, pipeline_);
    EXPECT_EQ(context_->validation_messages.load(), 0u);
    gpu_.reset();
    context_.reset();
  }

  // Culls `batch` for the view and returns the output words of each level, as many as counted.
  std::vector<std::vector<uint32_t>> cull(const CullBatch& batch, const CullView& view,
                                          gpu::CullState* state = nullptr) {
    VkDevice device = context_->device.device;
    Buffer host = createBuffer(context_->allocator, batch.output.size,
                               VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback);
    VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    allocate.commandPool = pool_;
    allocate.commandBufferCount = 1;
    VkCommandBuffer cb;
    VK_CHECK(vkAllocateCommandBuffers(device, &allocate, &cb));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    VK_CHECK(vkBeginCommandBuffer(cb, &begin));
    const CullBatch* batches[] = {&batch};
    recordCull(cb, pipeline_, batches, view);
    recordMemoryDependency(cb, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                           VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                           VK_ACCESS_2_TRANSFER_READ_BIT);
    const VkBufferCopy region{0, 0, batch.output.size};
    vkCmdCopyBuffer(cb, batch.output.buffer, host.buffer, 1, &region);
    Buffer host_state = createBuffer(context_->allocator, sizeof(gpu::CullState),
                                     VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback);
    const VkBufferCopy state_region{0, 0, sizeof(gpu::CullState)};
    vkCmdCopyBuffer(cb, batch.state.buffer, host_state.buffer, 1, &state_region);
    recordMemoryDependency(cb, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    VK_CHECK(vkEndCommandBuffer(cb));
    const uint64_t uploads = flushStaging(context_->staging);
    waitStaging(context_->staging, uploads);
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cb;
    VK_CHECK(vkQueueSubmit(context_->device.queue, 1, &submit, VK_NULL_HANDLE));
    VK_CHECK(vkQueueWaitIdle(context_->device.queue));
    vkFreeCommandBuffers(device, pool_, 1, &cb);
    const glm::uvec4 counts = readCullCounts(batch);
    const auto* words = static_cast<const uint32_t*>(host.data);
    if (state) std::memcpy(state, host_state.data, sizeof(gpu::CullState));
    destroyBuffer(context_->allocator, host_state);
    if (batch.mode == gpu::kCullModeCommands) {  // one list, every level
      std::vector<std::vector<uint32_t>> list{{words, words + counts.x * batch.payload_words}};
      destroyBuffer(context_->allocator, host);
      return list;
    }
    std::vector<std::vector<uint32_t>> levels(batch.levels);
    for (uint32_t l = 0; l < batch.levels; ++l) {
      const uint32_t* first = words + batch.levelOffset(l) / 4;
      levels[l].assign(first, first + counts[int(l)] * batch.payload_words);
    }
    destroyBuffer(context_->allocator, host);
    return levels;
  }

  CullBatch makeBatch(const std::vector<Box>& boxes, uint32_t levels, std::array<float, 2> lod,
                      std::span<const uint32_t> bins = {}, uint32_t bin_count = 1) {
    std::vector<gpu::CullObject> objects;
    std::vector<uint32_t> payloads;
    for (uint32_t i = 0; i < boxes.size(); ++i) {
      const float bin = bins.empty() ? 0.0f : static_cast<float>(bins[i]);
      objects.push_back({glm::vec4(boxes[i].lo, bin), glm::vec4(boxes[i].hi, 0)});
      payloads.push_back(i);
    }
    const std::vector<uint32_t> templates(levels * 5, 7u);
    CullBatchDesc desc;
    desc.objects = objects;
    desc.payload_words = 1;
    desc.mode = gpu::kCullModeInstances;
    desc.levels = levels;
    desc.lod_distances_m = lod;
    desc.command_templates = templates;
    desc.payloads = payloads;
    desc.output_usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
    desc.bins = bin_count;
    return createCullBatch(*gpu_, pipeline_, desc);
  }

  std::unique_ptr<VulkanContext> context_;
  std::unique_ptr<GpuContext> gpu_;
  CullPipeline pipeline_;
  VkCommandPool pool_ = VK_NULL_HANDLE;
};

std::vector<Camera> testCameras() {
  std::vector<Camera> cameras;
  const double headings[] = {0, 37, 90, 200, 315};
  const double pitches[] = {-30, -5, -80, 10, -45};
  for (int i = 0; i < 5; ++i) {
    Camera c;
    c.position = {-50.0 + 30 * i, 20.0 - 15 * i, 5.0 + 20 * i};
    c.heading_deg = headings[i];
    c.pitch_deg = pitches[i];
    c.fov_deg = 40 + 10 * i;
    cameras.push_back(c);
  }
  return cameras;
}

TEST_F(GpuCullTest, MatchesCpuFrustumReference) {
  // Several workgroups, the last one partial.
  const std::vector<Box> boxes = randomBoxes(3000, 7);
  CullBatch batch = makeBatch(boxes, 1, {1e30f, 1e30f});
  for (const Camera& camera : testCameras()) {
    FrameOptions options;
    options.width = 320;
    options.height = 200;
    const glm::mat4 view_proj = makeFrameUniforms(camera, options).view_proj;
    const Frustum frustum = frustumFromViewProjection(view_proj);
    const std::vector<uint32_t> drawn = cull(batch, cullView(view_proj, camera.position))[0];
    EXPECT_TRUE(std::is_sorted(drawn.begin(), drawn.end())) << "output keeps the objects' order";
    std::vector<bool> is_drawn(boxes.size(), false);
    for (uint32_t i : drawn) {
      ASSERT_LT(i, boxes.size());
      EXPECT_FALSE(is_drawn[i]) << "object " << i << " drawn twice";
      is_drawn[i] = true;
    }
    uint32_t inside = 0;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const glm::vec3 t(kToleranceM);
      const bool surely_in = mayBeVisible(frustum, boxes[i].lo + t, boxes[i].hi - t);
      const bool maybe_in = mayBeVisible(frustum, boxes[i].lo - t, boxes[i].hi + t);
      if (surely_in) {
        EXPECT_TRUE(is_drawn[i]) << "dropped object " << i << " inside the frustum";
      }
      if (!maybe_in) {
        EXPECT_FALSE(is_drawn[i]) << "drew object " << i << " outside the frustum";
      }
      inside += surely_in;
    }
    // The cameras see part of the field, not all or nothing.
    EXPECT_GT(inside, 0u);
    EXPECT_LT(drawn.size(), boxes.size() * 3 / 4);
  }
  destroyCullBatch(context_->allocator, context_->device.device, batch);
}

TEST_F(GpuCullTest, LevelsFollowDistanceAndCountsFillTheCommands) {
  const std::vector<Box> boxes = randomBoxes(1000, 11);
  CullBatch batch = makeBatch(boxes, 3, {80, 200});
  CullView view = cullView(glm::mat4(1), glm::dvec3(10, -20, 30));
  view.frustum = false;  // every object, sorted by distance only
  const auto levels = cull(batch, view);
  std::size_t total = 0;
  for (uint32_t l = 0; l < 3; ++l) {
    EXPECT_TRUE(std::is_sorted(levels[l].begin(), levels[l].end()));
    EXPECT_GT(levels[l].size(), 0u) << "level " << l;
    total += levels[l].size();
    for (uint32_t i : levels[l]) {
      const float d = distanceToBox(boxes[i], view.eye);
      const float lo = l == 0 ? 0.0f : l == 1 ? 79.99f : 199.99f;
      const float hi = l == 0 ? 80.01f : l == 1 ? 200.01f : 1e9f;
      EXPECT_TRUE(d > lo && d < hi) << "level " << l << " at " << d << " m";
    }
  }
  EXPECT_EQ(total, boxes.size());
  // The counts read back are those the indirect draws consume.
  const glm::uvec4 counts = readCullCounts(batch);
  EXPECT_EQ(counts.x + counts.y + counts.z, boxes.size());
  view.lod = false;  // levels off: everything at level 0
  EXPECT_EQ(cull(batch, view)[0].size(), boxes.size());
  destroyCullBatch(context_->allocator, context_->device.device, batch);
}

TEST_F(GpuCullTest, BinsGiveEachBinItsStretchOfTheOutput) {
  // Objects sorted by bin, a few bins empty; over several views (the per-bin counts must start
  // from zero each frame), every bin's command covers exactly its visible objects.
  const std::vector<Box> boxes = randomBoxes(2000, 5);
  constexpr uint32_t kBins = 11;
  std::vector<uint32_t> bins(boxes.size());
  std::mt19937 random(3);
  for (uint32_t& b : bins) b = random() % kBins;
  for (uint32_t& b : bins) if (b == 4 || b == 9) b = 0;
  std::sort(bins.begin(), bins.end());
  CullBatch batch = makeBatch(boxes, 1, {1e30f, 1e30f}, bins, kBins);
  for (const Camera& camera : testCameras()) {
    FrameOptions options;
    options.width = 320;
    options.height = 200;
    const glm::mat4 view_proj = makeFrameUniforms(camera, options).view_proj;
    gpu::CullState state{};
    const std::vector<uint32_t> drawn = cull(batch, cullView(view_proj, camera.position), &state)[0];
    uint32_t first = 0;
    for (uint32_t b = 0; b < kBins; ++b) {
      const uint32_t* command = state.bin_commands + b * 5;
      const uint32_t expected =
          static_cast<uint32_t>(std::count_if(drawn.begin(), drawn.end(), [&](uint32_t i) { return bins[i] == b; }));
      EXPECT_EQ(command[0], 7u) << "the template's vertex count";
      EXPECT_EQ(command[1], expected) << "bin " << b;
      EXPECT_EQ(command[3], first) << "bin " << b << " starts after the bins before it";
      for (uint32_t k = command[3]; k < command[3] + command[1] && k < drawn.size(); ++k)
        EXPECT_EQ(bins[drawn[k]], b);
      EXPECT_EQ(state.bin_counts[b], 0u) << "cleared for the next frame";
      first += command[1];
    }
    EXPECT_EQ(first, drawn.size());
  }
  destroyCullBatch(context_->allocator, context_->device.device, batch);
}

// Commands with distance levels (buildings): one list in the objects' order, each object's
// command of its level, the counts per level and the drawn indices summed.
TEST_F(GpuCullTest, CommandLevelsKeepOneOrderedList) {
  const std::vector<Box> boxes = randomBoxes(1000, 13);
  std::vector<gpu::CullObject> objects;
  std::vector<uint32_t> commands;
  for (uint32_t i = 0; i < boxes.size(); ++i) {
    objects.push_back({glm::vec4(boxes[i].lo, 0), glm::vec4(boxes[i].hi, 0)});
    // index count 30 - 10 * level, instance 1, first index: the object and level.
    for (uint32_t l = 0; l < 3; ++l)
      commands.insert(commands.end(), {30 - 10 * l, 1, i * 4 + l, 0, 0});
  }
  CullBatchDesc desc;
  desc.objects = objects;
  desc.payload_words = 5;
  desc.mode = gpu::kCullModeCommands;
  desc.levels = 3;
  desc.lod_distances_m = {80, 200};
  desc.payloads = commands;
  desc.output_usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
  CullBatch batch = createCullBatch(*gpu_, pipeline_, desc);
  Camera camera;
  camera.position = {10, -20, 30};
  camera.heading_deg = 30;
  camera.pitch_deg = -20;
  camera.fov_deg = 90;
  FrameOptions options;
  options.width = 320;
  options.height = 200;
  const glm::mat4 view_proj = makeFrameUniforms(camera, options).view_proj;
  CullView view = cullView(view_proj, camera.position);
  const std::vector<uint32_t> list = cull(batch, view)[0];
  const glm::uvec4 counts = readCullCounts(batch);
  ASSERT_EQ(list.size(), counts.x * 5);
  ASSERT_GT(counts.x, 50u);
  uint32_t per_level[3] = {0, 0, 0}, indices = 0;
  int previous = -1;
  for (std::size_t c = 0; c < list.size(); c += 5) {
    const uint32_t object = list[c + 2] / 4, level = list[c + 2] % 4;
    ASSERT_LT(object, boxes.size());
    ASSERT_LT(level, 3u);
    EXPECT_GT(int(object), previous) << "output keeps the objects' order";
    previous = int(object);
    EXPECT_EQ(list[c], 30 - 10 * level);
    const float d = distanceToBox(boxes[object], view.eye);
    const float lo = level == 0 ? 0.0f : level == 1 ? 79.99f : 199.99f;
    const float hi = level == 0 ? 80.01f : level == 1 ? 200.01f : 1e9f;
    EXPECT_TRUE(d > lo && d < hi) << "level " << level << " at " << d << " m";
    ++per_level[level];
    indices += list[c];
  }
  for (uint32_t l = 0; l < 3; ++l) EXPECT_GT(per_level[l], 0u) << "level " << l;
  EXPECT_EQ(counts.y, per_level[1]);
  EXPECT_EQ(counts.z, per_level[2]);
  EXPECT_EQ(readCullDrawnIndices(batch), indices);
  // A view's distances replace the batch's; levels off puts everything at level 0.
  view.lod_distances_m = {1e6f, 2e6f};
  cull(batch, view);
  EXPECT_EQ(readCullCounts(batch).y + readCullCounts(batch).z, 0u);
  EXPECT_EQ(readCullCounts(batch).x, counts.x);
  view.lod_distances_m = {0, 0};
  view.lod = false;
  cull(batch, view);
  EXPECT_EQ(readCullDrawnIndices(batch), counts.x * 30);
  destroyCullBatch(context_->allocator, context_->device.device, batch);
}

TEST_F(GpuCullTest, EmptyAndInvertedObjectsDrawNothing) {
  std::vector<Box> boxes = randomBoxes(300, 3);
  for (std::size_t i = 0; i < boxes.size(); i += 2) std::swap(boxes[i].lo, boxes[i].hi);
  CullBatch batch = makeBatch(boxes, 1, {1e30f, 1e30f});
  CullView view = cullView(glm::mat4(1), glm::dvec3(0));
  view.frustum = false;
  const auto drawn = cull(batch, view)[0];
  EXPECT_EQ(drawn.size(), boxes.size() / 2);
  for (uint32_t i : drawn) EXPECT_EQ(i % 2, 1u);
  destroyCullBatch(context_->allocator, context_->device.device, batch);
  CullBatch empty = makeBatch({}, 1, {1e30f, 1e30f});
  EXPECT_EQ(empty.object_count, 0u);
  EXPECT_EQ(readCullCounts(empty), glm::uvec4(0));
}

}  // namespace
}  // namespace polis
