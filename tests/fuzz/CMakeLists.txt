# Fuzz targets, one per parser. By default each is linked with a replay driver and runs its seed
# corpus plus deterministic mutations as a CTest; with -DPOLIS_FUZZ=ON and clang they are
# libFuzzer binaries (`build/fuzz/tests/fuzz/fuzz_osm_xml tests/fuzz/corpus/osm_xml`).
option(POLIS_FUZZ "Build fuzz targets with libFuzzer (clang only)" OFF)

function(polis_fuzz_target name library)
  set(target fuzz_${name})
  add_executable(${target} fuzz_${name}.cpp)
  target_link_libraries(${target} PRIVATE ${library})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(POLIS_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  else()
    target_sources(${target} PRIVATE fuzz_driver.cpp)
    add_test(NAME fuzz.${name}
             COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} 300)
    set_tests_properties(fuzz.${name} PROPERTIES LABELS "unit;fuzz" TIMEOUT 120)
  endif()
endfunction()

polis_fuzz_target(tag_values polis_importers)
polis_fuzz_target(osm_xml polis_importers)
polis_fuzz_target(facade_asset_gltf polis_importers)
polis_fuzz_target(grammar polis_grammar)
if(POLIS_WITH_VULKAN)
  polis_fuzz_target(scene_toml polis_app)
endif()
