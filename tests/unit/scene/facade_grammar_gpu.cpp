// The generated facade GLSL agrees with the CPU reference evaluator: every shipped grammar on
// a grid of points over several wall frames, run as a compute shader on the test device
// (lavapipe in CI). Mismatches are allowed only within a hair of a cell edge.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "engine/resources.hpp"
#include "engine/vk_check.hpp"
#include "engine/vulkan_context.hpp"
#include "grammar/evaluator.hpp"
#include "grammar/glsl_codegen.hpp"
#include "grammar/spirv_compiler.hpp"

namespace polis {
namespace {

using grammar::EvalResult;
using grammar::FacadeAttributes;

// 16 words in, 12 words out per sample; the shader below reads and writes this layout.
constexpr uint32_t kInWords = 16, kOutWords = 12;

std::string computeShader(const std::string& facade_glsl) {
  return "#version 450\nlayout(local_size_x = 64) in;\n" + facade_glsl + R"(
layout(std430, set = 0, binding = 0) readonly buffer In { uint words[]; } src;
layout(std430, set = 0, binding = 1) writeonly buffer Out { uint words[]; } dst;
layout(push_constant) uniform Push { uint count; } pc;
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= pc.count) return;
  uint b = i * 16u;
  FacadeQuery q;
  q.uv = vec2(uintBitsToFloat(src.words[b]), uintBitsToFloat(src.words[b + 1u]));
  q.size = vec2(uintBitsToFloat(src.words[b + 2u]), uintBitsToFloat(src.words[b + 3u]));
  q.levels = uintBitsToFloat(src.words[b + 4u]);
  q.seed = src.words[b + 5u]; q.building_class = src.words[b + 6u]; q.shop_kind = src.words[b + 7u];
  q.material = src.words[b + 8u]; q.entrance_count = src.words[b + 9u];
  q.entrance_u = vec4(uintBitsToFloat(src.words[b + 10u]), uintBitsToFloat(src.words[b + 11u]),
                      uintBitsToFloat(src.words[b + 12u]), uintBitsToFloat(src.words[b + 13u]));
  q.entrance_main_mask = src.words[b + 14u];
  FacadeHit h = evalFacade(src.words[b + 15u], q);
  uint o = i * 12u;
  dst.words[o] = h.terminal; dst.words[o + 1u] = h.cell_key;
  dst.words[o + 2u] = floatBitsToUint(h.cell_min.x); dst.words[o + 3u] = floatBitsToUint(h.cell_min.y);
  dst.words[o + 4u] = floatBitsToUint(h.cell_size.x); dst.words[o + 5u] = floatBitsToUint(h.cell_size.y);
  dst.words[o + 6u] = floatBitsToUint(h.depth);
  dst.words[o + 7u] = floatBitsToUint(h.local.x); dst.words[o + 8u] = floatBitsToUint(h.local.y);
}
)";
}

struct Sample {
  uint32_t grammar;
  FacadeAttributes facade;
  float u, v;
};

uint32_t bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}
float flt(uint32_t u) {
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

std::vector<Sample> samples(const grammar::Library& lib) {
  std::vector<Sample> out;
  const float frames[][3] = {{1.5f, 9.0f, 3}, {6.3f, 3.1f, 1}, {11.7f, 16.2f, 5}, {27.0f, 7.5f, 2}, {48.5f, 22.0f, 7}};
  for (uint32_t g = 0; g < lib.grammars.size(); ++g)
    for (const auto& fr : frames)
      for (uint32_t variant = 0; variant < 2; ++variant) {
        FacadeAttributes f;
        f.width_m = fr[0];
        f.height_m = fr[1];
        f.levels = fr[2];
        f.seed = 1000u * g + static_cast<uint32_t>(fr[0] * 10) + variant;
        f.building_class = lib.grammars[g].classes.empty() ? grammar::BuildingClass::Other : lib.grammars[g].classes[0];
        f.shop_kind = variant;
        f.entrance_count = 2;
        f.entrance_u = {fr[0] * 0.31f, fr[0] * 0.77f, 0, 0};
        f.entrance_main_mask = 1u + variant;
        for (int i = 0; i < 32; ++i)
          for (int j = 0; j < 32; ++j)
            out.push_back({g, f, fr[0] * (static_cast<float>(i) + 0.37f) / 32.0f, fr[1] * (static_cast<float>(j) + 0.61f) / 32.0f});
      }
  return out;
}

std::vector<uint32_t> runOnGpu(VulkanContext& ctx, const std::vector<uint32_t>& spirv, const std::vector<uint32_t>& in, size_t count) {
  VkDevice device = ctx.device.device;
  Buffer src = createBuffer(ctx.allocator, in.size() * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::Upload);
  Buffer dst = createBuffer(ctx.allocator, count * kOutWords * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::Readback);
  std::memcpy(src.data, in.data(), in.size() * 4);

  VkShaderModuleCreateInfo module_info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  module_info.codeSize = spirv.size() * 4;
  module_info.pCode = spirv.data();
  VkShaderModule module;
  VK_CHECK(vkCreateShaderModule(device, &module_info, nullptr, &module));
  VkDescriptorSetLayoutBinding bindings[2] = {};
  for (uint32_t b = 0; b < 2; ++b) {
    bindings[b].binding = b;
    bindings[b].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    bindings[b].descriptorCount = 1;
    bindings[b].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
  }
  VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set_info.bindingCount = 2;
  set_info.pBindings = bindings;
  VkDescriptorSetLayout set_layout;
  VK_CHECK(vkCreateDescriptorSetLayout(device, &set_info, nullptr, &set_layout));
  VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, 4};
  VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout_info.setLayoutCount = 1;
  layout_info.pSetLayouts = &set_layout;
  layout_info.pushConstantRangeCount = 1;
  layout_info.pPushConstantRanges = &push;
  VkPipelineLayout layout;
  VK_CHECK(vkCreatePipelineLayout(device, &layout_info, nullptr, &layout));
  VkComputePipelineCreateInfo pipeline_info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  pipeline_info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  pipeline_info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  pipeline_info.stage.module = module;
  pipeline_info.stage.pName = "main";
  pipeline_info.layout = layout;
  VkPipeline pipeline;
  VK_CHECK(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &pipeline_info, nullptr, &pipeline));

  VkDescriptorPoolSize pool_size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2};
  VkDescriptorPoolCreateInfo dpool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dpool_info.maxSets = 1;
  dpool_info.poolSizeCount = 1;
  dpool_info.pPoolSizes = &pool_size;
  VkDescriptorPool dpool;
  VK_CHECK(vkCreateDescriptorPool(device, &dpool_info, nullptr, &dpool));
  VkDescriptorSetAllocateInfo set_alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  set_alloc.descriptorPool = dpool;
  set_alloc.descriptorSetCount = 1;
  set_alloc.pSetLayouts = &set_layout;
  VkDescriptorSet set;
  VK_CHECK(vkAllocateDescriptorSets(device, &set_alloc, &set));
  VkDescriptorBufferInfo infos[2] = {{src.buffer, 0, VK_WHOLE_SIZE}, {dst.buffer, 0, VK_WHOLE_SIZE}};
  VkWriteDescriptorSet writes[2] = {};
  for (uint32_t b = 0; b < 2; ++b) {
    writes[b] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[b].dstSet = set;
    writes[b].dstBinding = b;
    writes[b].descriptorCount = 1;
    writes[b].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[b].pBufferInfo = &infos[b];
  }
  vkUpdateDescriptorSets(device, 2, writes, 0, nullptr);

  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.queueFamilyIndex = ctx.device.queue_family;
  VkCommandPool pool;
  VK_CHECK(vkCreateCommandPool(device, &pool_info, nullptr, &pool));
  VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocate.commandPool = pool;
  allocate.commandBufferCount = 1;
  VkCommandBuffer cmd;
  VK_CHECK(vkAllocateCommandBuffers(device, &allocate, &cmd));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0, nullptr);
  const uint32_t n = static_cast<uint32_t>(count);
  vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, 4, &n);
  vkCmdDispatch(cmd, (n + 63) / 64, 1, 1);
  VkMemoryBarrier2 to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  to_host.srcStageMask = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
  to_host.srcAccessMask = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
  to_host.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
  to_host.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.memoryBarrierCount = 1;
  dependency.pMemoryBarriers = &to_host;
  vkCmdPipelineBarrier2(cmd, &dependency);
  VK_CHECK(vkEndCommandBuffer(cmd));
  VkCommandBufferSubmitInfo command_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  command_info.commandBuffer = cmd;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &command_info;
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence;
  VK_CHECK(vkCreateFence(device, &fence_info, nullptr, &fence));
  VK_CHECK(vkQueueSubmit2(ctx.device.queue, 1, &submit, fence));
  VK_CHECK(vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX));

  const auto* words = static_cast<const uint32_t*>(dst.data);
  std::vector<uint32_t> out(words, words + count * kOutWords);
  vkDestroyFence(device, fence, nullptr);
  vkDestroyCommandPool(device, pool, nullptr);
  vkDestroyDescriptorPool(device, dpool, nullptr);
  vkDestroyPipeline(device, pipeline, nullptr);
  vkDestroyPipelineLayout(device, layout, nullptr);
  vkDestroyDescriptorSetLayout(device, set_layout, nullptr);
  vkDestroyShaderModule(device, module, nullptr);
  destroyBuffer(ctx.allocator, src);
  destroyBuffer(ctx.allocator, dst);
  return out;
}

// Distance from (u, v) to the nearest edge of any cell on its CPU descent is not tracked, so
// "near an edge" is judged on the leaf cells of both sides.
bool nearEdge(float u, float v, float x0, float y0, float w, float h) {
  constexpr float kHair = 2e-3f;
  return std::fabs(u - x0) < kHair || std::fabs(u - (x0 + w)) < kHair || std::fabs(v - y0) < kHair ||
         std::fabs(v - (y0 + h)) < kHair;
}

TEST(FacadeGrammarGpu, ShippedLibraryMatchesTheCpuEvaluator) {
  const auto lib = grammar::loadLibrary({std::filesystem::path(POLIS_SOURCE_DIR) / "grammar" / "library"});
  ASSERT_TRUE(lib.ok) << grammar::formatDiagnostics(lib.diagnostics);
  const auto spirv = grammar::compileToSpirv(computeShader(grammar::generateGlsl(lib.library)), grammar::ShaderStage::Compute, {});
  ASSERT_TRUE(spirv.ok) << spirv.error;

  const auto s = samples(lib.library);
  std::vector<uint32_t> in(s.size() * kInWords);
  for (size_t i = 0; i < s.size(); ++i) {
    const auto& f = s[i].facade;
    uint32_t* w = &in[i * kInWords];
    w[0] = bits(s[i].u); w[1] = bits(s[i].v); w[2] = bits(f.width_m); w[3] = bits(f.height_m);
    w[4] = bits(f.levels); w[5] = f.seed; w[6] = static_cast<uint32_t>(f.building_class); w[7] = f.shop_kind;
    w[8] = static_cast<uint32_t>(f.material); w[9] = f.entrance_count;
    for (int e = 0; e < 4; ++e) w[10 + e] = bits(f.entrance_u[e]);
    w[14] = f.entrance_main_mask; w[15] = s[i].grammar;
  }
  DeviceOptions options;
  options.validate = true;
  auto ctx = createVulkanContext(options);
  const auto out = runOnGpu(*ctx, spirv.words, in, s.size());

  size_t exact = 0, edge = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    const EvalResult cpu = grammar::evaluate(lib.library, s[i].grammar, s[i].facade, s[i].u, s[i].v);
    const uint32_t* g = &out[i * kOutWords];
    const bool same = g[0] == cpu.terminal && g[1] == cpu.cell_key &&
                      std::fabs(flt(g[2]) - cpu.cell_min.x) < 1e-3f && std::fabs(flt(g[3]) - cpu.cell_min.y) < 1e-3f &&
                      std::fabs(flt(g[4]) - cpu.cell_size.x) < 1e-3f && std::fabs(flt(g[5]) - cpu.cell_size.y) < 1e-3f &&
                      flt(g[6]) == cpu.depth_m && std::fabs(flt(g[7]) - cpu.local.x) < 1e-3f &&
                      std::fabs(flt(g[8]) - cpu.local.y) < 1e-3f;
    if (same) {
      ++exact;
      continue;
    }
    ++edge;
    EXPECT_TRUE(nearEdge(s[i].u, s[i].v, cpu.cell_min.x, cpu.cell_min.y, cpu.cell_size.x, cpu.cell_size.y) ||
                nearEdge(s[i].u, s[i].v, flt(g[2]), flt(g[3]), flt(g[4]), flt(g[5])))
        << lib.library.grammars[s[i].grammar].ir.name << " at " << s[i].u << "," << s[i].v << " on "
        << s[i].facade.width_m << "x" << s[i].facade.height_m << ": cpu terminal " << cpu.terminal << " gpu " << g[0];
  }
  std::printf("%zu samples, %zu identical, %zu differ near a cell edge\n", s.size(), exact, edge);
  EXPECT_GE(exact, s.size() * 995 / 1000) << edge << " of " << s.size() << " differ";
  EXPECT_EQ(ctx->validation_messages.load(), 0u);
}

}  // namespace
}  // namespace polis
