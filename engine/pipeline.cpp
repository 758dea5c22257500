#include "engine/pipeline.hpp"

#include <cstdio>
#include <string>

#include "engine/vk_check.hpp"
#include "shaders/embedded_shaders.hpp"

namespace polis {

VkShaderModule createShaderModule(VkDevice device, std::string_view name) {
  const ShaderBinary binary = findEmbeddedShader(name);
  if (!binary.code) {
    std::string known;
    for (std::string_view shader : embeddedShaderNames()) known += " " + std::string(shader);
    std::fprintf(stderr, "polis: no embedded shader '%.*s'; embedded:%s\n",
                 static_cast<int>(name.size()), name.data(), known.c_str());
    ENGINE_FATAL("unknown shader name");
  }
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = binary.size_bytes;
  info.pCode = binary.code;
  VkShaderModule module = VK_NULL_HANDLE;
  VK_CHECK(vkCreateShaderModule(device, &info, nullptr, &module));
  return module;
}

VkPipeline createGraphicsPipeline(VkDevice device, const GraphicsPipelineDesc& desc) {
  VkPipelineShaderStageCreateInfo stages[2]{};
  uint32_t stage_count = 0;
  stages[stage_count++] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                           nullptr,
                           0,
                           VK_SHADER_STAGE_VERTEX_BIT,
                           desc.vertex,
                           "main",
                           desc.vertex_specialization};
  if (desc.fragment)
    stages[stage_count++] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                             nullptr,
                             0,
                             VK_SHADER_STAGE_FRAGMENT_BIT,
                             desc.fragment,
                             "main",
                             desc.fragment_specialization};

  VkPipelineVertexInputStateCreateInfo vertex_input{
      VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vertex_input.vertexBindingDescriptionCount =
      static_cast<uint32_t>(desc.vertex_input.bindings.size());
  vertex_input.pVertexBindingDescriptions = desc.vertex_input.bindings.data();
  vertex_input.vertexAttributeDescriptionCount =
      static_cast<uint32_t>(desc.vertex_input.attributes.size());
  vertex_input.pVertexAttributeDescriptions = desc.vertex_input.attributes.data();

  VkPipelineInputAssemblyStateCreateInfo input_assembly{
      VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  input_assembly.topology = desc.topology;

  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;

  VkPipelineRasterizationStateCreateInfo rasterization{
      VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  rasterization.polygonMode = VK_POLYGON_MODE_FILL;
  rasterization.cullMode = desc.cull_mode;
  rasterization.frontFace = desc.front_face;
  rasterization.lineWidth = 1.0f;

  VkPipelineMultisampleStateCreateInfo multisample{
      VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;

  VkPipelineDepthStencilStateCreateInfo depth{
      VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = desc.depth_format != VK_FORMAT_UNDEFINED;
  depth.depthWriteEnable = desc.depth_write;
  depth.depthCompareOp = desc.depth_compare;

  VkPipelineColorBlendAttachmentState blend_attachment{};
  blend_attachment.colorWriteMask =
      desc.color_write ? VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                             VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT
                       : 0u;
  if (desc.alpha_blend) {
    blend_attachment.blendEnable = VK_TRUE;
    blend_attachment.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
    blend_attachment.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    blend_attachment.colorBlendOp = VK_BLEND_OP_ADD;
    blend_attachment.srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO;
    blend_attachment.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    blend_attachment.alphaBlendOp = VK_BLEND_OP_ADD;
  }
  const bool has_color = desc.color_format != VK_FORMAT_UNDEFINED;
  VkPipelineColorBlendStateCreateInfo blend{
      VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = has_color ? 1 : 0;
  blend.pAttachments = &blend_attachment;

  const VkDynamicState dynamic_states[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = 2;
  dynamic.pDynamicStates = dynamic_states;

  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = has_color ? 1 : 0;
  rendering.pColorAttachmentFormats = &desc.color_format;
  rendering.depthAttachmentFormat = desc.depth_format;

  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.pNext = &rendering;
  info.stageCount = stage_count;
  info.pStages = stages;
  info.pVertexInputState = &vertex_input;
  info.pInputAssemblyState = &input_assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &rasterization;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blend;
  info.pDynamicState = &dynamic;
  info.layout = desc.layout;

  VkPipeline pipeline = VK_NULL_HANDLE;
  VK_CHECK(vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  return pipeline;
}

PassPipelines createPassPipelines(VkDevice device, GraphicsPipelineDesc desc) {
  PassPipelines pipelines;

  GraphicsPipelineDesc depth = desc;
  depth.fragment = VK_NULL_HANDLE;
  depth.color_format = VK_FORMAT_UNDEFINED;
  depth.depth_compare = VK_COMPARE_OP_GREATER;
  depth.depth_write = true;
  pipelines.depth = createGraphicsPipeline(device, depth);

  desc.depth_compare = VK_COMPARE_OP_EQUAL;
  desc.depth_write = false;
  pipelines.color_equal = createGraphicsPipeline(device, desc);

  desc.depth_compare = VK_COMPARE_OP_GREATER;
  desc.depth_write = true;
  pipelines.color_write = createGraphicsPipeline(device, desc);
  return pipelines;
}

void destroyPassPipelines(VkDevice device, PassPipelines& pipelines) {
  for (VkPipeline pipeline : {pipelines.depth, pipelines.color_equal, pipelines.color_write})
    if (pipeline) vkDestroyPipeline(device, pipeline, nullptr);
  pipelines = {};
}

}  // namespace polis
