// Device creation on the CI device (lavapipe) with validation, and memory sub-allocation on it.
#include <gtest/gtest.h>

#include <string>

#include "engine/resources.hpp"
#include "engine/vulkan_context.hpp"

namespace polis {
namespace {

DeviceOptions validated() {
  DeviceOptions options;
  options.validate = true;
  return options;
}

TEST(Device, CreatesWithValidationAndNoMessages) {
  auto context = createVulkanContext(validated());
  ASSERT_NE(context->device.device, VK_NULL_HANDLE);
  ASSERT_NE(context->device.queue, VK_NULL_HANDLE);
  EXPECT_TRUE(context->instance.validation);
  std::printf("device: %s\n", context->device.properties.deviceName);
  EXPECT_EQ(context->validation_messages.load(), 0u);
  ::testing::internal::CaptureStderr();
  context.reset();  // leaks would be reported (and printed) here
  const std::string printed = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(printed.find("[vulkan"), std::string::npos) << printed;
}

TEST(Device, RanksDiscreteAboveIntegratedAboveCpu) {
  EXPECT_GT(deviceTypeRank(VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU),
            deviceTypeRank(VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU));
  EXPECT_GT(deviceTypeRank(VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU),
            deviceTypeRank(VK_PHYSICAL_DEVICE_TYPE_CPU));
  EXPECT_GT(deviceTypeRank(VK_PHYSICAL_DEVICE_TYPE_CPU),
            deviceTypeRank(VK_PHYSICAL_DEVICE_TYPE_OTHER));
}

TEST(Device, NameSubstringSelectsTheDevice) {
  auto any = createVulkanContext(validated());
  const std::string name = any->device.properties.deviceName;
  any.reset();
  DeviceOptions options = validated();
  options.gpu_name = name.substr(0, 4);
  auto chosen = createVulkanContext(options);
  EXPECT_EQ(std::string(chosen->device.properties.deviceName).substr(0, 4), options.gpu_name);
  EXPECT_EQ(chosen->validation_messages.load(), 0u);
}

TEST(DeviceDeathTest, UnknownNameListsTheDevices) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  DeviceOptions options;
  options.gpu_name = "no-such-gpu-anywhere";
  EXPECT_DEATH(createVulkanContext(options),
               "whose name contains 'no-such-gpu-anywhere'; devices found:");
}

TEST(Memory, BuffersShareBlocksAlignedAndReuseFreedSpace) {
  auto context = createVulkanContext(validated());
  MemoryAllocator& allocator = context->allocator;
  const uint32_t blocks_before = memoryStats(allocator).block_count;

  Buffer a =
      createBuffer(allocator, 1000, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal);
  Buffer b =
      createBuffer(allocator, 3000, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal);
  Buffer c =
      createBuffer(allocator, 64, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUsage::DeviceLocal);
  EXPECT_EQ(a.allocation.memory, b.allocation.memory) << "one vkAllocateMemory for many buffers";
  EXPECT_EQ(b.allocation.memory, c.allocation.memory);
  const VkDeviceSize storage_alignment =
      context->device.properties.limits.minStorageBufferOffsetAlignment;
  EXPECT_EQ(b.allocation.offset % storage_alignment, 0u);
  EXPECT_GE(b.allocation.offset, a.allocation.offset + 1000);

  const VkDeviceSize freed_offset = b.allocation.offset;
  destroyBuffer(allocator, b);
  Buffer d =
      createBuffer(allocator, 2000, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal);
  EXPECT_EQ(d.allocation.offset, freed_offset) << "freed space is handed out again";

  // Optimal images live in other blocks than buffers (bufferImageGranularity).
  Image image = createImage2D(allocator, {64, 64}, VK_FORMAT_R8G8B8A8_UNORM,
                              VK_IMAGE_USAGE_SAMPLED_BIT, VK_IMAGE_ASPECT_COLOR_BIT);
  EXPECT_NE(image.allocation.memory, a.allocation.memory);

  // Larger than a block: a dedicated allocation.
  Buffer huge = createBuffer(allocator, allocator.block_size + 4096,
                             VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal);
  EXPECT_EQ(huge.allocation.block, kDedicatedBlock);
  EXPECT_EQ(memoryStats(allocator).dedicated_count, 1u);

  Buffer mapped =
      createBuffer(allocator, 256, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::Upload);
  ASSERT_NE(mapped.data, nullptr);
  static_cast<char*>(mapped.data)[255] = 1;  // persistently mapped, writable

  const MemoryStats stats = memoryStats(allocator);
  EXPECT_LE(stats.block_count, blocks_before + 3u)
      << "buffer block, image block, maybe upload block";
  for (Buffer* buffer : {&a, &c, &d, &huge, &mapped}) destroyBuffer(allocator, *buffer);
  destroyImage(allocator, image);
  EXPECT_EQ(memoryStats(allocator).dedicated_count, 0u);
  EXPECT_EQ(context->validation_messages.load(), 0u);
}

}  // namespace
}  // namespace polis
