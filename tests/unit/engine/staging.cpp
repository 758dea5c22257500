// The staging ring streams uploads larger than itself and the data arrives intact.
#include <gtest/gtest.h>

#include <cstring>
#include <numeric>
#include <vector>

#include "engine/resources.hpp"
#include "engine/vk_check.hpp"
#include "engine/vulkan_context.hpp"

namespace polis {
namespace {

// Copies `source` into a host-visible buffer after the staged uploads completed (the submit
// waits on the ring's timeline) and returns its bytes.
std::vector<uint8_t> readBack(VulkanContext& context, const Buffer& source) {
  VkDevice device = context.device.device;
  Buffer host = createBuffer(context.allocator, source.size, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                             MemoryUsage::Readback);
  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.queueFamilyIndex = context.device.queue_family;
  VkCommandPool pool;
  VK_CHECK(vkCreateCommandPool(device, &pool_info, nullptr, &pool));
  VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocate.commandPool = pool;
  allocate.commandBufferCount = 1;
  VkCommandBuffer command_buffer;
  VK_CHECK(vkAllocateCommandBuffers(device, &allocate, &command_buffer));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  VK_CHECK(vkBeginCommandBuffer(command_buffer, &begin));
  VkBufferCopy region{0, 0, source.size};
  vkCmdCopyBuffer(command_buffer, source.buffer, host.buffer, 1, &region);
  VkMemoryBarrier2 to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  to_host.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  to_host.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  to_host.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
  to_host.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.memoryBarrierCount = 1;
  dependency.pMemoryBarriers = &to_host;
  vkCmdPipelineBarrier2(command_buffer, &dependency);
  VK_CHECK(vkEndCommandBuffer(command_buffer));

  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = context.staging.timeline;
  wait.value = flushStaging(context.staging);
  wait.stageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  VkCommandBufferSubmitInfo command_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  command_info.commandBuffer = command_buffer;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.waitSemaphoreInfoCount = 1;
  submit.pWaitSemaphoreInfos = &wait;
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &command_info;
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence;
  VK_CHECK(vkCreateFence(device, &fence_info, nullptr, &fence));
  VK_CHECK(vkQueueSubmit2(context.device.queue, 1, &submit, fence));
  VK_CHECK(vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX));

  const auto* bytes = static_cast<const uint8_t*>(host.data);
  std::vector<uint8_t> result(bytes, bytes + source.size);
  vkDestroyFence(device, fence, nullptr);
  vkDestroyCommandPool(device, pool, nullptr);
  destroyBuffer(context.allocator, host);
  return result;
}

std::vector<uint8_t> pattern(size_t size) {
  std::vector<uint8_t> data(size);
  uint32_t state = 12345;
  for (uint8_t& byte : data) {
    state = state * 1664525u + 1013904223u;
    byte = static_cast<uint8_t>(state >> 24);
  }
  return data;
}

DeviceOptions validated() {
  DeviceOptions options;
  options.validate = true;
  return options;
}

TEST(Staging, UploadLargerThanTheRingArrivesIntact) {
  constexpr VkDeviceSize kRing = 1 << 20, kChunk = 256 << 10;
  auto context = createVulkanContext(validated(), kRing, kChunk);
  const std::vector<uint8_t> data = pattern(5 * kRing + 12345);  // odd size: a partial last chunk
  Buffer destination =
      createBuffer(context->allocator, data.size(),
                   VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                   MemoryUsage::DeviceLocal);
  stageBufferUpload(context->staging, destination.buffer, 0, data.data(), data.size());

  EXPECT_GE(context->staging.batches_submitted, data.size() / kChunk) << "one submit per chunk";
  EXPECT_GT(context->staging.host_waits, 0u) << "the ring wrapped and waited for old chunks only";
  EXPECT_TRUE(readBack(*context, destination) == data);
  destroyBuffer(context->allocator, destination);
  EXPECT_EQ(context->validation_messages.load(), 0u);
}

TEST(Staging, ManySmallUploadsAtOffsetsShareBatches) {
  auto context = createVulkanContext(validated());
  const std::vector<uint8_t> data = pattern(1 << 20);
  Buffer destination =
      createBuffer(context->allocator, data.size(),
                   VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                   MemoryUsage::DeviceLocal);
  constexpr size_t kPiece = 1000;  // not a multiple of the ring alignment
  for (size_t offset = 0; offset < data.size(); offset += kPiece)
    stageBufferUpload(context->staging, destination.buffer, offset, data.data() + offset,
                      std::min(kPiece, data.size() - offset));
  EXPECT_EQ(context->staging.batches_submitted, 0u) << "1 MiB fits one open 4 MiB chunk";
  EXPECT_TRUE(readBack(*context, destination) == data);
  EXPECT_EQ(context->staging.batches_submitted, 1u);
  EXPECT_EQ(context->staging.host_waits, 0u);
  destroyBuffer(context->allocator, destination);
  EXPECT_EQ(context->validation_messages.load(), 0u);
}

TEST(Staging, DefaultRingStreamsMoreThanItsSize) {
  auto context = createVulkanContext(validated());
  const std::vector<uint8_t> data = pattern(kStagingRingSize + kStagingRingSize / 2);
  Buffer destination =
      createBuffer(context->allocator, data.size(),
                   VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                   MemoryUsage::DeviceLocal);
  stageBufferUpload(context->staging, destination.buffer, 0, data.data(), data.size());
  EXPECT_TRUE(readBack(*context, destination) == data);
  destroyBuffer(context->allocator, destination);
  EXPECT_EQ(context->validation_messages.load(), 0u);
}

}  // namespace
}  // namespace polis
