#pragma once
// One command buffer recorded and submitted on its own: start-up work (texture uploads, bakes,
// ImGui's font atlas) outside the frame loop.
#include <vulkan/vulkan.h>

#include <functional>

namespace polis {

// Begins `command_buffer` (one-time submit), lets `record` fill it, ends it and submits it
// alone on `queue`, signalling `fence`. The caller waits on the fence.
void recordAndSubmit(VkQueue queue, VkCommandBuffer command_buffer, VkFence fence,
                     const std::function<void(VkCommandBuffer)>& record);

}  // namespace polis
