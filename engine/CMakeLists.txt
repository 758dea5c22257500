# Vulkan engine: core (device, memory, resources, staging, queries, pipelines), the frame
# pipeline and the render modules. It owns its input types (engine/input/) and knows no city:
# scene/ translates the city model into them (cmake/layering.cmake checks it).
find_package(Vulkan REQUIRED)

add_library(polis_engine STATIC
  fatal.cpp
  vk_check.cpp
  instance.cpp
  device.cpp
  offset_allocator.cpp
  memory.cpp
  resources.cpp
  staging.cpp
  timestamps.cpp
  statistics_queries.cpp
  shader_interface.cpp
  pipeline.cpp
  camera.cpp
  render_targets.cpp
  barriers.cpp
  frame_graph.cpp
  shader_reflection.cpp
  frame_pipeline.cpp
  cluster_math.cpp
  shadow_cascades.cpp
  shadow_maps.cpp
  light_clusters.cpp
  vulkan_context.cpp
  module_registry.cpp
  renderer.cpp
  modules/mesh_buffers.cpp
  modules/static_mesh_module.cpp
  modules/culled_ranges.cpp
  modules/module_slot.cpp
  modules/buildings_module.cpp
  modules/ground_module.cpp
  modules/terrain_module.cpp
  frustum.cpp
  gpu_cull.cpp
  mesh_lod.cpp
  range_lod.cpp
  modules/ground_layers_module.cpp
  modules/instanced_module.cpp
  modules/vehicles_module.cpp
  modules/facade_module.cpp
  modules/facade_slot.cpp
  modules/facade_detail.cpp
  modules/facade_textures.cpp
  one_shot.cpp
  atmosphere_uniforms.cpp
  modules/uniform_block.cpp
  modules/lamp_glow_module.cpp
  modules/atmosphere_module.cpp
  modules/sky_module.cpp
  modules/precipitation_module.cpp
  swapchain.cpp
  window_surface.cpp
)
target_include_directories(polis_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(polis_engine
  PUBLIC polis_environment Vulkan::Vulkan glm::glm
  PRIVATE polis_shaders)
# `VkFooInfo info{VK_STRUCTURE_TYPE_FOO_INFO};` (sType set, the rest zero) is the idiom for
# Vulkan structs; -Wextra's missing-field-initializers would flag every one of them.
target_compile_options(polis_engine PUBLIC -Wno-missing-field-initializers)
# Distance levels of instanced meshes are simplified at load (engine/mesh_lod.hpp).
find_library(MESHOPTIMIZER_LIBRARY meshoptimizer REQUIRED)
find_path(MESHOPTIMIZER_INCLUDE_DIR meshoptimizer.h REQUIRED)
target_include_directories(polis_engine PRIVATE ${MESHOPTIMIZER_INCLUDE_DIR})
target_link_libraries(polis_engine PRIVATE ${MESHOPTIMIZER_LIBRARY})
# Descriptor set layouts from the shaders' SPIR-V (engine/shader_reflection.hpp): Debian's
# SPIRV-Cross C API (libspirv-cross-c-shared-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPIRV_CROSS_C REQUIRED IMPORTED_TARGET spirv-cross-c-shared)
target_link_libraries(polis_engine PRIVATE PkgConfig::SPIRV_CROSS_C)
