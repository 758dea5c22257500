#pragma once
// Vulkan instance with optional Khronos validation. Every validation warning or error is printed
// to stderr and counted, so tests can require a count of zero.
#include <vulkan/vulkan.h>

#include <atomic>
#include <cstdint>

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
// must outlive the instance.
Instance createInstance(bool validate, std::atomic<uint32_t>* message_count);
void destroyInstance(Instance& instance);

}  // namespace polis
