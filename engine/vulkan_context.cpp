#include "engine/vulkan_context.hpp"

#include "engine/vk_check.hpp"

namespace polis {

std::unique_ptr<VulkanContext> createVulkanContext(const DeviceOptions& options,
                                                   VkDeviceSize staging_size,
                                                   VkDeviceSize staging_chunk) {
  auto context = std::make_unique<VulkanContext>();
  context->instance = createInstance(validationWanted(options.validate),
                                     &context->validation_messages, options.window_extensions);
  context->device = createDevice(pickPhysicalDevice(context->instance.instance, options.gpu_name),
                                 !options.window_extensions.empty());
  context->allocator =
      createMemoryAllocator(context->device, kMemoryBlockSize, options.memory_limit_bytes);
  const MemoryKindScope kind(context->allocator, MemoryKind::Staging);
  context->staging =
      createStagingRing(context->device, context->allocator, staging_size, staging_chunk);
  return context;
}

VulkanContext::~VulkanContext() {
  if (device.device) VK_CHECK(vkDeviceWaitIdle(device.device));
  if (staging.device) destroyStagingRing(staging, allocator);
  if (allocator.device) destroyMemoryAllocator(allocator);
  destroyDevice(device);
  destroyInstance(instance);
}

}  // namespace polis
