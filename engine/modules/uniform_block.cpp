#include "engine/modules/uniform_block.hpp"

#include "engine/device.hpp"
#include "engine/vk_check.hpp"

namespace polis {

UniformBlock createUniformBlock(GpuContext& gpu, size_t size) {
  VkDevice vk = gpu.device.device;
  UniformBlock block;
  const VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1,
                                             VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                                             nullptr};
  VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set_info.bindingCount = 1;
  set_info.pBindings = &binding;
  VK_CHECK(vkCreateDescriptorSetLayout(vk, &set_info, nullptr, &block.set_layout));

  const VkDescriptorSetLayout sets[] = {gpu.frame_set_layout, block.set_layout};
  VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout_info.setLayoutCount = 2;
  layout_info.pSetLayouts = sets;
  VK_CHECK(vkCreatePipelineLayout(vk, &layout_info, nullptr, &block.pipeline_layout));

  const VkDescriptorPoolSize pool_size{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1};
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.maxSets = 1;
  pool_info.poolSizeCount = 1;
  pool_info.pPoolSizes = &pool_size;
  VK_CHECK(vkCreateDescriptorPool(vk, &pool_info, nullptr, &block.pool));
  VkDescriptorSetAllocateInfo allocate{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  allocate.descriptorPool = block.pool;
  allocate.descriptorSetCount = 1;
  allocate.pSetLayouts = &block.set_layout;
  VK_CHECK(vkAllocateDescriptorSets(vk, &allocate, &block.set));

  block.buffer = createBuffer(gpu.allocator, size, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUsage::Upload);
  const VkDescriptorBufferInfo info{block.buffer.buffer, 0, size};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = block.set;
  write.dstBinding = 0;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  write.pBufferInfo = &info;
  vkUpdateDescriptorSets(vk, 1, &write, 0, nullptr);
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
