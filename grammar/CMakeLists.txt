# Facade grammar language: parser, IR, evaluator and GLSL generator, run-time SPIR-V
# compilation, over the facade vocabulary below. Builds and tests without Vulkan.
# Debian's glslang config needs Threads found first.
find_package(Threads REQUIRED)
find_package(glslang CONFIG REQUIRED)

# The facade vocabulary importers, city and grammars share: wall attributes, shop kinds and
# icons, terminals and materials. No compiler and no glslang, so importers can name shop kinds
# without linking the grammar compiler.
add_library(polis_facade_vocabulary STATIC
  facade_attributes.cpp
  wall_attribute_table.cpp
  shop_kinds.cpp
  terminal_info.cpp
)
target_include_directories(polis_facade_vocabulary PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(polis_facade_vocabulary PUBLIC cxx_std_20)
target_link_libraries(polis_facade_vocabulary PUBLIC glm::glm)

add_library(polis_grammar STATIC
  compile_diagnostics.cpp
  parser.cpp
  compiler.cpp
  library.cpp
  evaluator.cpp
  glsl_codegen.cpp
  spirv_compiler.cpp
)
target_include_directories(polis_grammar PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(polis_grammar PUBLIC cxx_std_20)
target_link_libraries(polis_grammar
  PUBLIC polis_facade_vocabulary glm::glm
  PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits polis_support)
