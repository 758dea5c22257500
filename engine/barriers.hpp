#pragma once
// Global memory dependencies (synchronization2). Image layout transitions live with the images.
#include <vulkan/vulkan.h>

namespace polis {

// One VkMemoryBarrier2 from (src_stage, src_access) to (dst_stage, dst_access).
void recordMemoryDependency(VkCommandBuffer command_buffer, VkPipelineStageFlags2 src_stage,
                            VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stage,
                            VkAccessFlags2 dst_access);

}  // namespace polis
