# Facade grammar language: attributes, shop kinds; parser, IR, evaluator and GLSL generator,
# run-time SPIR-V compilation. Builds and tests without Vulkan.
# Debian's glslang config needs Threads found first.
find_package(Threads REQUIRED)
find_package(glslang CONFIG REQUIRED)

add_library(polis_grammar STATIC
  facade_attributes.cpp
  shop_kinds.cpp
  terminal_info.cpp
  diagnostics.cpp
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
  PUBLIC glm::glm
  PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
