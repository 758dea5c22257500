#include "engine/shader_reflection.hpp"

#include <spirv_cross/spirv_cross_c.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "engine/fatal.hpp"
#include "engine/vk_check.hpp"
#include "shaders/embedded_shaders.hpp"

namespace polis {
namespace {

[[noreturn]] void reflectionFailed(std::string_view shader, std::string_view what) {
  std::fprintf(stderr, "polis: reflecting shader '%.*s': %.*s\n", int(shader.size()),
               shader.data(), int(what.size()), what.data());
  ENGINE_FATAL("shader reflection failed");
}

VkShaderStageFlagBits stageOf(SpvExecutionModel model) {
  switch (model) {
    case SpvExecutionModelVertex:
      return VK_SHADER_STAGE_VERTEX_BIT;
    case SpvExecutionModelFragment:
      return VK_SHADER_STAGE_FRAGMENT_BIT;
    case SpvExecutionModelGLCompute:
      return VK_SHADER_STAGE_COMPUTE_BIT;
    default:
      return VK_SHADER_STAGE_ALL;
  }
}

// SPIRV-Cross's resource kinds that are descriptors, and their Vulkan types.
struct DescriptorKind {
  spvc_resource_type resource;
  VkDescriptorType descriptor;
};
constexpr DescriptorKind kDescriptorKinds[] = {
    {SPVC_RESOURCE_TYPE_UNIFORM_BUFFER, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER},
    {SPVC_RESOURCE_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {SPVC_RESOURCE_TYPE_SAMPLED_IMAGE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
    {SPVC_RESOURCE_TYPE_STORAGE_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
    {SPVC_RESOURCE_TYPE_SEPARATE_IMAGE, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE},
    {SPVC_RESOURCE_TYPE_SEPARATE_SAMPLERS, VK_DESCRIPTOR_TYPE_SAMPLER},
};

void addBinding(ShaderInterface& into, uint32_t set, const VkDescriptorSetLayoutBinding& binding,
                std::string_view what) {
  if (into.sets.size() <= set) into.sets.resize(set + 1);
  std::vector<VkDescriptorSetLayoutBinding>& bindings = into.sets[set];
  auto it = std::lower_bound(bindings.begin(), bindings.end(), binding.binding,
                             [](const VkDescriptorSetLayoutBinding& b, uint32_t value) {
                               return b.binding < value;
                             });
  if (it == bindings.end() || it->binding != binding.binding) {
    bindings.insert(it, binding);
    return;
  }
  if (it->descriptorType != binding.descriptorType || it->descriptorCount != binding.descriptorCount)
    reflectionFailed(what, "set " + std::to_string(set) + " binding " +
                               std::to_string(binding.binding) +
                               " declared with two types or array sizes");
  it->stageFlags |= binding.stageFlags;
}

}  // namespace

std::span<const VkDescriptorSetLayoutBinding> ShaderInterface::set(uint32_t index) const {
  if (index >= sets.size()) return {};
  return sets[index];
}

ShaderInterface reflectSpirv(std::span<const uint32_t> spirv, std::string_view name) {
  spvc_context context = nullptr;
  if (spvc_context_create(&context) != SPVC_SUCCESS) reflectionFailed(name, "no SPIRV-Cross context");
  ShaderInterface out;
  auto fail = [&](const char* step) {
    const std::string message = std::string(step) + ": " + spvc_context_get_last_error_string(context);
    spvc_context_destroy(context);
    reflectionFailed(name, message);
  };
  spvc_parsed_ir ir = nullptr;
  if (spvc_context_parse_spirv(context, spirv.data(), spirv.size(), &ir) != SPVC_SUCCESS)
    fail("parse");
  spvc_compiler compiler = nullptr;
  if (spvc_context_create_compiler(context, SPVC_BACKEND_NONE, ir, SPVC_CAPTURE_MODE_TAKE_OWNERSHIP,
                                   &compiler) != SPVC_SUCCESS)
    fail("compiler");
  const VkShaderStageFlags stage = stageOf(spvc_compiler_get_execution_model(compiler));
  spvc_resources resources = nullptr;
  if (spvc_compiler_create_shader_resources(compiler, &resources) != SPVC_SUCCESS) fail("resources");

  for (const DescriptorKind& kind : kDescriptorKinds) {
    const spvc_reflected_resource* list = nullptr;
    size_t count = 0;
    if (spvc_resources_get_resource_list_for_type(resources, kind.resource, &list, &count) !=
        SPVC_SUCCESS)
      fail("resource list");
    for (size_t i = 0; i < count; ++i) {
      const uint32_t set = spvc_compiler_get_decoration(compiler, list[i].id, SpvDecorationDescriptorSet);
      const uint32_t binding = spvc_compiler_get_decoration(compiler, list[i].id, SpvDecorationBinding);
      const spvc_type type = spvc_compiler_get_type_handle(compiler, list[i].type_id);
      uint32_t array = 1;
      for (unsigned d = 0; d < spvc_type_get_num_array_dimensions(type); ++d)
        array *= std::max<uint32_t>(1, spvc_type_get_array_dimension(type, d));
      addBinding(out, set, {binding, kind.descriptor, array, stage, nullptr}, name);
    }
  }

  const spvc_reflected_resource* push = nullptr;
  size_t push_count = 0;
  if (spvc_resources_get_resource_list_for_type(resources, SPVC_RESOURCE_TYPE_PUSH_CONSTANT, &push,
                                                &push_count) != SPVC_SUCCESS)
    fail("push constants");
  if (push_count > 0) {
    size_t size = 0;
    const spvc_type type = spvc_compiler_get_type_handle(compiler, push[0].base_type_id);
    if (spvc_compiler_get_declared_struct_size(compiler, type, &size) != SPVC_SUCCESS)
      fail("push constant size");
    out.push_constants = {stage, 0, uint32_t(size)};
  }
  spvc_context_destroy(context);
  return out;
}

void mergeInterface(ShaderInterface& into, const ShaderInterface& other, std::string_view what) {
  for (uint32_t set = 0; set < other.sets.size(); ++set)
    for (const VkDescriptorSetLayoutBinding& binding : other.sets[set])
      addBinding(into, set, binding, what);
  if (other.push_constants.size > 0) {
    into.push_constants.stageFlags |= other.push_constants.stageFlags;
    into.push_constants.size = std::max(into.push_constants.size, other.push_constants.size);
  }
}

ShaderInterface reflectShaders(std::span<const std::string_view> names) {
  ShaderInterface out;
  for (std::string_view name : names) {
    const ShaderBinary binary = findEmbeddedShader(name);
    if (!binary.code) reflectionFailed(name, "no such embedded shader");
    mergeInterface(out, reflectSpirv({binary.code, binary.size_bytes / 4}, name), name);
  }
  return out;
}

std::string interfaceMismatch(const ShaderInterface& shader,
                              std::span<const std::span<const VkDescriptorSetLayoutBinding>> layouts,
                              uint32_t push_size) {
  for (uint32_t set = 0; set < shader.sets.size(); ++set)
    for (const VkDescriptorSetLayoutBinding& b : shader.sets[set]) {
      const std::string where = "set " + std::to_string(set) + " binding " + std::to_string(b.binding);
      if (set >= layouts.size()) return where + ": the pipeline has no such set";
      auto it = std::find_if(layouts[set].begin(), layouts[set].end(),
                             [&](const VkDescriptorSetLayoutBinding& l) { return l.binding == b.binding; });
      if (it == layouts[set].end()) return where + ": not in the layout";
      if (it->descriptorType != b.descriptorType || it->descriptorCount != b.descriptorCount)
        return where + ": another type or array size than the layout's";
      if ((it->stageFlags & b.stageFlags) != b.stageFlags)
        return where + ": the layout does not show it to the shader's stage";
    }
  if (shader.push_constants.size > push_size)
    return "push constants of " + std::to_string(shader.push_constants.size) +
           " bytes, the layout has " + std::to_string(push_size);
  return {};
}

VkDescriptorSetLayout createSetLayout(VkDevice device,
                                      std::span<const VkDescriptorSetLayoutBinding> bindings) {
  VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  info.bindingCount = uint32_t(bindings.size());
  info.pBindings = bindings.data();
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorSetLayout(device, &info, nullptr, &layout));
  return layout;
}

DescriptorSets allocateDescriptorSets(VkDevice device, VkDescriptorSetLayout layout,
                                      std::span<const VkDescriptorSetLayoutBinding> bindings,
                                      uint32_t sets) {
  std::vector<VkDescriptorPoolSize> sizes;
  for (const VkDescriptorSetLayoutBinding& b : bindings) {
    auto it = std::find_if(sizes.begin(), sizes.end(),
                           [&](const VkDescriptorPoolSize& s) { return s.type == b.descriptorType; });
    if (it == sizes.end()) it = sizes.insert(sizes.end(), {b.descriptorType, 0});
    it->descriptorCount += b.descriptorCount * sets;
  }
  DescriptorSets out;
  VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool.maxSets = sets;
  pool.poolSizeCount = uint32_t(sizes.size());
  pool.pPoolSizes = sizes.data();
  VK_CHECK(vkCreateDescriptorPool(device, &pool, nullptr, &out.pool));
  const std::vector<VkDescriptorSetLayout> layouts(sets, layout);
  out.sets.resize(sets);
  VkDescriptorSetAllocateInfo allocate{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  allocate.descriptorPool = out.pool;
  allocate.descriptorSetCount = sets;
  allocate.pSetLayouts = layouts.data();
  VK_CHECK(vkAllocateDescriptorSets(device, &allocate, out.sets.data()));
  return out;
}

void writeBufferDescriptor(VkDevice device, VkDescriptorSet set,
                           std::span<const VkDescriptorSetLayoutBinding> bindings,
                           uint32_t binding, VkBuffer buffer, VkDeviceSize range) {
  auto it = std::find_if(bindings.begin(), bindings.end(),
                         [&](const VkDescriptorSetLayoutBinding& b) { return b.binding == binding; });
  ENGINE_REQUIRE(it != bindings.end(), "writeBufferDescriptor: the shaders declare no such binding");
  const VkDescriptorBufferInfo info{buffer, 0, range};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set;
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = it->descriptorType;
  write.pBufferInfo = &info;
  vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
}

}  // namespace polis
