# Small system helpers every layer may use; no dependencies.
add_library(polis_support STATIC atomic_file.cpp)
target_include_directories(polis_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(polis_support PUBLIC cxx_std_20)
