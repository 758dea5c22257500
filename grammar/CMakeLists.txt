# Facade grammar language: attributes, shop kinds; parser, IR, evaluator and GLSL generator
# join here. Builds and tests without Vulkan.
add_library(polis_grammar STATIC
  facade_attributes.cpp
  shop_kinds.cpp
)
target_include_directories(polis_grammar PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(polis_grammar PUBLIC cxx_std_20)
