#include "engine/modules/uniform_block.hpp"

#include "engine/device.hpp"
#include "engine/fatal.hpp"
#include "engine/shader_reflection.hpp"
#include "engine/vk_check.hpp"

namespace polis {

UniformBlock createUniformBlock(GpuContext& gpu, size_t size,
                                std::span<const std::string_view> shaders) {
  VkDevice vk = gpu.device.device;
  UniformBlock block;
  const std::vector<VkDescriptorSetLayoutBinding> bindings =
      reflectShaders(shaders).sets.at(kUniformBlockSet);
  ENGINE_REQUIRE(bindings.size() == 1 && bindings[0].binding == 0 &&
                     bindings[0].descriptorType == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                 "createUniformBlock: the shaders' set 1 is not one uniform buffer at binding 0");
  block.set_layout = createSetLayout(vk, bindings);

  const VkDescriptorSetLayout sets[] = {gpu.frame_set_layout, block.set_layout};
  VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout_info.setLayoutCount = 2;
  layout_info.pSetLayouts = sets;
  VK_CHECK(vkCreatePipelineLayout(vk, &layout_info, nullptr, &block.pipeline_layout));

  DescriptorSets allocated = allocateDescriptorSets(vk, block.set_layout, bindings, 1);
  block.pool = allocated.pool;
  block.set = allocated.sets[0];

  block.buffer = createBuffer(gpu.allocator, size, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUsage::Upload);
  writeBufferDescriptor(vk, block.set, bindings, 0, block.buffer.buffer, size);
  return block;
}

void destroyUniformBlock(GpuContext& gpu, UniformBlock& block) {
  VkDevice vk = gpu.device.device;
  destroyBuffer(gpu.allocator, block.buffer);
  vkDestroyDescriptorPool(vk, block.pool, nullptr);
  vkDestroyPipelineLayout(vk, block.pipeline_layout, nullptr);
  vkDestroyDescriptorSetLayout(vk, block.set_layout, nullptr);
  block = {};
}

void bindUniformBlock(VkCommandBuffer command_buffer, const UniformBlock& block) {
  vkCmdBindDescriptorSets(command_buffer, VK_PIPELINE_BIND_POINT_GRAPHICS, block.pipeline_layout, 1, 1,
                          &block.set, 0, nullptr);
}

}  // namespace polis
