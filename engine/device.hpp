#pragma once
// Physical device choice and the logical device: one queue for graphics, compute and transfer.
// Headless: no surface and no present support is asked for.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>

namespace polis {

struct Device {
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queue_family = 0;
  uint32_t timestamp_valid_bits = 0;  // 0: the queue cannot write timestamps
  VkPhysicalDeviceProperties properties{};
  VkPhysicalDeviceMemoryProperties memory_properties{};
};

// Higher is preferred: discrete > integrated > virtual > CPU > other.
int deviceTypeRank(VkPhysicalDeviceType type);

// The best usable device (Vulkan 1.3, a graphics+compute queue, the features createDevice
// enables). Non-empty gpu_name picks the best usable device whose name contains it. Aborts
// with the list of devices and why each is unusable when nothing fits.
VkPhysicalDevice pickPhysicalDevice(VkInstance instance, const std::string& gpu_name);

// Enables pipelineStatisticsQuery, multiDrawIndirect, fragmentStoresAndAtomics,
// drawIndirectCount, timelineSemaphore, synchronization2 and dynamicRendering;
// pickPhysicalDevice guarantees they exist. `swapchain` also enables VK_KHR_swapchain for a
// window sink (aborts with a message when the device lacks it); headless devices leave it off.
Device createDevice(VkPhysicalDevice physical, bool swapchain = false);
void destroyDevice(Device& device);

}  // namespace polis
