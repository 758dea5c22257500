#pragma once
// Shader modules from the embedded SPIR-V, and graphics pipelines for dynamic rendering.
#include <vulkan/vulkan.h>

#include <string_view>

#include "engine/shader_interface.hpp"

namespace polis {

// name: a shader source file name in shaders/, e.g. "mesh.vert". Aborts listing the embedded
// shaders when there is none of that name.
VkShaderModule createShaderModule(VkDevice device, std::string_view name);

struct GraphicsPipelineDesc {
  VkShaderModule vertex = VK_NULL_HANDLE;
  VkShaderModule fragment = VK_NULL_HANDLE;  // VK_NULL_HANDLE: depth only, no fragment shader
  // Constants of the vertex shader fixed at pipeline creation (nullptr: none); must outlive the
  // call. Unlike push constants they leave the pipeline layout, and so set compatibility, alone.
  const VkSpecializationInfo* vertex_specialization = nullptr;
  const VkSpecializationInfo* fragment_specialization = nullptr;  // likewise
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VertexInput vertex_input;
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkCullModeFlags cull_mode = VK_CULL_MODE_BACK_BIT;
  VkFrontFace front_face = VK_FRONT_FACE_COUNTER_CLOCKWISE;  // meshes wind CCW seen from outside
  VkFormat color_format = VK_FORMAT_UNDEFINED;               // UNDEFINED: no colour attachment
  VkFormat depth_format = VK_FORMAT_UNDEFINED;
  VkCompareOp depth_compare = VK_COMPARE_OP_GREATER;  // reversed-Z: nearer is greater
  bool depth_write = true;
  // false: the colour attachment is left alone (shaders that only write storage buffers).
  bool color_write = true;
  // Premultiplied-style "over" blending (src alpha, 1 - src alpha): rain, particles.
  bool alpha_blend = false;
};

// Viewport and scissor are dynamic state. No depth bias: CPU devices (llvmpipe) key their
// triangle-setup code on the bias factors and keep only 64 such variants, each eviction
// draining the whole device, so draws ordered by distinct biases made every frame recompile
// (ground_layers_module.hpp orders its layers in the vertex shader instead). Blending off;
// colour write mask RGBA.
VkPipeline createGraphicsPipeline(VkDevice device, const GraphicsPipelineDesc& desc);

// The three variants every opaque module needs, built from one description whose vertex
// shader is shared by all three (so depth is bit-identical and EQUAL works):
struct PassPipelines {
  VkPipeline depth = VK_NULL_HANDLE;        // prepass: no fragment shader, GREATER, writes on
  VkPipeline color_equal = VK_NULL_HANDLE;  // after the prepass: EQUAL, writes off
  VkPipeline color_write = VK_NULL_HANDLE;  // no prepass: GREATER, writes on
};

// desc.fragment and desc.color_format describe the colour variants; depth/compare fields are
// set per variant.
PassPipelines createPassPipelines(VkDevice device, GraphicsPipelineDesc desc);
void destroyPassPipelines(VkDevice device, PassPipelines& pipelines);

}  // namespace polis
