#pragma once
// Always-on Vulkan result checks: the frame loop never throws, so a failed call prints where it
// happened (file:line, the call, the VkResult's name) and aborts. Release builds keep the check
// because CI runs Release.
#include <vulkan/vulkan.h>

#include "engine/fatal.hpp"

namespace polis {

const char* vkResultName(VkResult result);

// Prints "file:line: call failed: VK_ERROR_..." to stderr and aborts.
[[noreturn]] void vkCheckFailed(const char* file, int line, const char* call, VkResult result);

}  // namespace polis

#define VK_CHECK(call)                                                     \
  do {                                                                     \
    VkResult vk_check_result_ = (call);                                    \
    if (vk_check_result_ != VK_SUCCESS)                                    \
      ::polis::vkCheckFailed(__FILE__, __LINE__, #call, vk_check_result_); \
  } while (0)
