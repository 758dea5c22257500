#include "engine/device.hpp"

#include <cstdio>
#include <cstring>
#include <optional>
#include <vector>

#include "engine/vk_check.hpp"

namespace polis {
namespace {

constexpr VkQueueFlags kQueueFlags = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;

const char* deviceTypeName(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return "discrete";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return "integrated";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return "virtual";
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return "cpu";
    default:
      return "other";
  }
}

std::optional<uint32_t> findQueueFamily(VkPhysicalDevice physical) {
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, families.data());
  for (uint32_t i = 0; i < count; ++i)
    if ((families[i].queueFlags & kQueueFlags) == kQueueFlags) return i;
  return std::nullopt;
}

// The feature chain createDevice enables; queried here first to know the device has it all.
struct FeatureChain {
  VkPhysicalDeviceFeatures2 core{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  VkPhysicalDeviceVulkan12Features v12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};

  FeatureChain() {
    core.pNext = &v12;
    v12.pNext = &v13;
  }
  FeatureChain(const FeatureChain&) = delete;  // the pNext pointers point into this object
  FeatureChain& operator=(const FeatureChain&) = delete;

  void require() {
    core.features.pipelineStatisticsQuery = VK_TRUE;   // fragment invocation counts per pass
    core.features.multiDrawIndirect = VK_TRUE;         // GPU-driven culling writes draw lists
    core.features.fragmentStoresAndAtomics = VK_TRUE;  // shaded-fragment counter, request lists
    v12.drawIndirectCount = VK_TRUE;
    v12.timelineSemaphore = VK_TRUE;  // staging ring reuse by signal value
    v13.synchronization2 = VK_TRUE;
    v13.dynamicRendering = VK_TRUE;  // no VkRenderPass/VkFramebuffer objects
  }
  // Empty when everything require() asks for is supported, else the missing names.
  std::string missing() const {
    std::string names;
    auto check = [&](VkBool32 value, const char* name) {
      if (!value) names += std::string(names.empty() ? "" : ", ") + name;
    };
    check(core.features.pipelineStatisticsQuery, "pipelineStatisticsQuery");
    check(core.features.multiDrawIndirect, "multiDrawIndirect");
    check(core.features.fragmentStoresAndAtomics, "fragmentStoresAndAtomics");
    check(v12.drawIndirectCount, "drawIndirectCount");
    check(v12.timelineSemaphore, "timelineSemaphore");
    check(v13.synchronization2, "synchronization2");
    check(v13.dynamicRendering, "dynamicRendering");
    return names;
  }
};

// Empty when usable, else why not.
std::string unusableReason(VkPhysicalDevice physical) {
  VkPhysicalDeviceProperties properties;
  vkGetPhysicalDeviceProperties(physical, &properties);
  if (properties.apiVersion < VK_API_VERSION_1_3) return "Vulkan 1.3 not supported";
  if (!findQueueFamily(physical)) return "no graphics+compute queue";
  FeatureChain features;
  vkGetPhysicalDeviceFeatures2(physical, &features.core);
  std::string missing = features.missing();
  if (!missing.empty()) return "missing features: " + missing;
  return {};
}

}  // namespace

int deviceTypeRank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return 1;
    default:
      return 0;
  }
}

VkPhysicalDevice pickPhysicalDevice(VkInstance instance, const std::string& gpu_name) {
  uint32_t count = 0;
  VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
  std::vector<VkPhysicalDevice> devices(count);
  VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, devices.data()));

  VkPhysicalDevice best = VK_NULL_HANDLE;
  int best_rank = -1;
  std::string listing;
  for (VkPhysicalDevice physical : devices) {
    VkPhysicalDeviceProperties properties;
    vkGetPhysicalDeviceProperties(physical, &properties);
    std::string reason = unusableReason(physical);
    listing += std::string("  ") + properties.deviceName + " (" +
               deviceTypeName(properties.deviceType) + ")" +
               (reason.empty() ? "" : ": unusable, " + reason) + "\n";
    if (!reason.empty()) continue;
    if (!gpu_name.empty() && std::string(properties.deviceName).find(gpu_name) == std::string::npos)
      continue;
    int rank = deviceTypeRank(properties.deviceType);
    if (rank > best_rank) {
      best = physical;
      best_rank = rank;
    }
  }
  if (!best) {
    std::fprintf(stderr, "polis: no usable Vulkan device%s%s%s; devices found:\n%s",
                 gpu_name.empty() ? "" : " whose name contains '", gpu_name.c_str(),
                 gpu_name.empty() ? "" : "'", listing.empty() ? "  (none)\n" : listing.c_str());
    ENGINE_FATAL("no Vulkan device to render with");
  }
  return best;
}

namespace {

bool deviceExtensionAvailable(VkPhysicalDevice physical, const char* name) {
  uint32_t count = 0;
  VK_CHECK(vkEnumerateDeviceExtensionProperties(physical, nullptr, &count, nullptr));
  std::vector<VkExtensionProperties> extensions(count);
  VK_CHECK(vkEnumerateDeviceExtensionProperties(physical, nullptr, &count, extensions.data()));
  for (const VkExtensionProperties& extension : extensions)
    if (std::strcmp(extension.extensionName, name) == 0) return true;
  return false;
}

}  // namespace

Device createDevice(VkPhysicalDevice physical, bool swapchain) {
  Device device;
  device.physical = physical;
  device.queue_family = *findQueueFamily(physical);
  vkGetPhysicalDeviceProperties(physical, &device.properties);
  vkGetPhysicalDeviceMemoryProperties(physical, &device.memory_properties);

  uint32_t family_count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &family_count, nullptr);
  std::vector<VkQueueFamilyProperties> families(family_count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &family_count, families.data());
  device.timestamp_valid_bits = families[device.queue_family].timestampValidBits;

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue_info.queueFamilyIndex = device.queue_family;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;

  FeatureChain features;
  features.require();

  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  info.pNext = &features.core;
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue_info;
  const char* swapchain_extension = VK_KHR_SWAPCHAIN_EXTENSION_NAME;
  if (swapchain) {
    ENGINE_REQUIRE(deviceExtensionAvailable(physical, swapchain_extension),
                   "a window was asked for but the device has no VK_KHR_swapchain");
    info.enabledExtensionCount = 1;
    info.ppEnabledExtensionNames = &swapchain_extension;
  }
  VK_CHECK(vkCreateDevice(physical, &info, nullptr, &device.device));
  vkGetDeviceQueue(device.device, device.queue_family, 0, &device.queue);
  return device;
}

void destroyDevice(Device& device) {
  if (device.device) vkDestroyDevice(device.device, nullptr);
  device = {};
}

}  // namespace polis
