#pragma once
// Memory dependencies and image layout transitions (synchronization2).
#include <vulkan/vulkan.h>

namespace polis {

// One VkMemoryBarrier2 from (src_stage, src_access) to (dst_stage, dst_access).
void recordMemoryDependency(VkCommandBuffer command_buffer, VkPipelineStageFlags2 src_stage,
                            VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stage,
                            VkAccessFlags2 dst_access);

// One image layout transition of `range`, to record alone or batched with others.
VkImageMemoryBarrier2 imageBarrier(VkImage image, const VkImageSubresourceRange& range,
                                   VkImageLayout old_layout, VkImageLayout new_layout,
                                   VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                                   VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access);
void recordImageBarrier(VkCommandBuffer command_buffer, const VkImageMemoryBarrier2& barrier);

}  // namespace polis
