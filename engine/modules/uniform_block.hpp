#pragma once
// One host-written uniform buffer in a descriptor set of its own (set 1 after the frame set),
// for modules whose per-frame data is a single small struct. Frames are synchronous, so one
// buffer written in prepare() suffices.
#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "engine/render_module.hpp"
#include "engine/resources.hpp"

namespace polis {

struct UniformBlock {
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VkDescriptorSet set = VK_NULL_HANDLE;
  VkPipelineLayout pipeline_layout = VK_NULL_HANDLE;  // set 0: frame, set 1: this block
  Buffer buffer;                                      // mapped: write through buffer.data
};

inline constexpr uint32_t kUniformBlockSet = 1;
// `size` bytes at binding 0 of set 1, for the embedded `shaders` that declare it there (their
// SPIR-V gives the layout's stages).
UniformBlock createUniformBlock(GpuContext& gpu, size_t size,
                                std::span<const std::string_view> shaders);
void destroyUniformBlock(GpuContext& gpu, UniformBlock& block);
// Binds set 1 (the frame pipeline has bound set 0).
void bindUniformBlock(VkCommandBuffer command_buffer, const UniformBlock& block);

}  // namespace polis
