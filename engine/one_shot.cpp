#include "engine/one_shot.hpp"

#include "engine/vk_check.hpp"

namespace polis {

void recordAndSubmit(VkQueue queue, VkCommandBuffer command_buffer, VkFence fence,
                     const std::function<void(VkCommandBuffer)>& record) {
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(command_buffer, &begin));
  record(command_buffer);
  VK_CHECK(vkEndCommandBuffer(command_buffer));
  VkCommandBufferSubmitInfo command{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  command.commandBuffer = command_buffer;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &command;
  VK_CHECK(vkQueueSubmit2(queue, 1, &submit, fence));
}

}  // namespace polis
