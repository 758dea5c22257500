// Descriptor layouts read from the embedded shaders' SPIR-V (engine/shader_reflection.hpp).
#include "engine/shader_reflection.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "shaders/shared/culling.h"
#include "shaders/shared/frame_data.h"
#include "shaders/shared/light_data.h"
#include "shaders/shared/shadow_data.h"

namespace polis {
namespace {

const VkDescriptorSetLayoutBinding* find(std::span<const VkDescriptorSetLayoutBinding> set,
                                         uint32_t binding) {
  auto it = std::find_if(set.begin(), set.end(),
                         [&](const VkDescriptorSetLayoutBinding& b) { return b.binding == binding; });
  return it == set.end() ? nullptr : &*it;
}

TEST(ShaderReflection, CullShaderDeclaresItsFiveBuffersAndParams) {
  constexpr std::string_view kCull[] = {"cull.comp"};
  const ShaderInterface cull = reflectShaders(kCull);
  ASSERT_EQ(cull.sets.size(), 1u);
  ASSERT_EQ(cull.set(0).size(), 5u);
  for (uint32_t binding : {gpu::kCullObjectsBinding, gpu::kCullSourceBinding, gpu::kCullOutputBinding,
                           gpu::kCullStateBinding, gpu::kCullGroupsBinding}) {
    const auto* b = find(cull.set(0), binding);
    ASSERT_NE(b, nullptr) << binding;
    EXPECT_EQ(b->descriptorType, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
    EXPECT_EQ(b->stageFlags, VkShaderStageFlags(VK_SHADER_STAGE_COMPUTE_BIT));
    EXPECT_EQ(b->descriptorCount, 1u);
  }
  EXPECT_EQ(cull.push_constants.size, sizeof(gpu::CullParams));
  EXPECT_EQ(cull.push_constants.stageFlags, VkShaderStageFlags(VK_SHADER_STAGE_COMPUTE_BIT));
}

TEST(ShaderReflection, StagesMergeOverTheShadersOfASet) {
  constexpr std::string_view kShaders[] = {"mesh.vert", "mesh.frag", "light_clusters.comp"};
  const ShaderInterface frame = reflectShaders(kShaders);
  const auto set = frame.set(gpu::kFrameSet);
  const auto* uniforms = find(set, gpu::kFrameUniformsBinding);
  ASSERT_NE(uniforms, nullptr);
  EXPECT_EQ(uniforms->descriptorType, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER);
  EXPECT_EQ(uniforms->stageFlags, VkShaderStageFlags(VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT |
                                                     VK_SHADER_STAGE_COMPUTE_BIT));
  const auto* lights = find(set, gpu::kLightsBinding);
  ASSERT_NE(lights, nullptr);
  EXPECT_EQ(lights->descriptorType, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
  EXPECT_NE(lights->stageFlags & VK_SHADER_STAGE_COMPUTE_BIT, 0u);
  const auto* shadow_map = find(set, gpu::kShadowMapBinding);
  ASSERT_NE(shadow_map, nullptr);
  EXPECT_EQ(shadow_map->descriptorType, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER);
  EXPECT_EQ(shadow_map->stageFlags, VkShaderStageFlags(VK_SHADER_STAGE_FRAGMENT_BIT));
  EXPECT_EQ(frame.push_constants.size, 0u);
  // Sorted by binding, as the pool and the writes expect.
  EXPECT_TRUE(std::is_sorted(set.begin(), set.end(), [](const auto& a, const auto& b) {
    return a.binding < b.binding;
  }));
}

TEST(ShaderReflectionDeathTest, ABindingDeclaredWithTwoTypesAborts) {
  ShaderInterface a, b;
  a.sets = {{{3, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr}}};
  b.sets = {{{3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}}};
  EXPECT_DEATH(mergeInterface(a, b, "second.frag"), "second.frag.*set 0 binding 3");
}

TEST(ShaderReflectionDeathTest, WordsThatAreNotSpirvAbortNamingTheShader) {
  const uint32_t garbage[] = {0xdeadbeef, 1, 2, 3, 4, 5};
  EXPECT_DEATH(reflectSpirv(garbage, "broken.frag"), "broken.frag");
}

}  // namespace
}  // namespace polis
