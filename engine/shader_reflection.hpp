#pragma once
// Descriptor set layouts, pools and push-constant ranges read from the shaders' SPIR-V
// (SPIRV-Cross's reflection), so that a binding added to a shader needs no C++ twin typed by
// hand: the layout is the union of what the named shaders declare in that set, each binding
// visible to the stages that declare it.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace polis {

struct ShaderInterface {
  // Per set index: its bindings, sorted by binding, stages merged over the shaders.
  std::vector<std::vector<VkDescriptorSetLayoutBinding>> sets;
  // One range covering every shader's push constants, their stages merged; size 0: none.
  VkPushConstantRange push_constants{0, 0, 0};

  std::span<const VkDescriptorSetLayoutBinding> set(uint32_t index) const;
};

// Reflects SPIR-V words (one module of one stage). Aborts with the shader's name on SPIR-V
// SPIRV-Cross cannot parse: shaders are built with the program, so that is a build defect.
ShaderInterface reflectSpirv(std::span<const uint32_t> spirv, std::string_view name);
// The union over embedded shaders by file name ("mesh.vert"); two shaders declaring one
// binding with different types abort naming both.
ShaderInterface reflectShaders(std::span<const std::string_view> names);
// Adds `other` into `into` (stages merged; a type conflict aborts, naming `what`).
void mergeInterface(ShaderInterface& into, const ShaderInterface& other, std::string_view what);

// Checks a shader built elsewhere (composed at run time) against the set layouts its pipeline
// uses, layouts[i] being set i: every binding it declares exists there with its type and
// array size and is visible to its stage, and its push constants fit in `push_size` bytes.
// Returns "" when it fits, else what does not.
std::string interfaceMismatch(const ShaderInterface& shader,
                              std::span<const std::span<const VkDescriptorSetLayoutBinding>> layouts,
                              uint32_t push_size = 0);

VkDescriptorSetLayout createSetLayout(VkDevice device,
                                      std::span<const VkDescriptorSetLayoutBinding> bindings);
// A pool for `sets` sets of this layout, and the sets allocated from it.
struct DescriptorSets {
  VkDescriptorPool pool = VK_NULL_HANDLE;
  std::vector<VkDescriptorSet> sets;
};
DescriptorSets allocateDescriptorSets(VkDevice device, VkDescriptorSetLayout layout,
                                      std::span<const VkDescriptorSetLayoutBinding> bindings,
                                      uint32_t sets);
// Writes a whole buffer into `binding` of `set`, with the type the layout declares there.
void writeBufferDescriptor(VkDevice device, VkDescriptorSet set,
                           std::span<const VkDescriptorSetLayoutBinding> bindings,
                           uint32_t binding, VkBuffer buffer, VkDeviceSize range = VK_WHOLE_SIZE);

}  // namespace polis
