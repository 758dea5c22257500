#pragma once
// Vulkan instance with optional Khronos validation. Every validation warning or error is printed
// to stderr and counted, so tests can require a count of zero.
#include <vulkan/vulkan.h>

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

namespace polis {

struct Instance {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  bool validation = false;
};

// True when `requested` or the environment has POLIS_VALIDATE=1.
bool validationWanted(bool requested);

// Vulkan 1.3 instance, no surface extensions (headless). With `validate`, enables
// VK_LAYER_KHRONOS_validation (aborts with a message if it is not installed) plus synchronization
// validation, and a messenger that increments *message_count per warning/error. message_count
// must outlive the instance. `window_extensions` (a window system's surface extensions) are
// enabled too; aborts with a message when one is missing.
Instance createInstance(bool validate, std::atomic<uint32_t>* message_count,
                        const std::vector<std::string>& window_extensions = {});
void destroyInstance(Instance& instance);

}  // namespace polis
