find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test file: tests/unit/<target>/<name>.cpp links polis_<target>.
# Extra arguments: the test files to build (names without .cpp); none: every file of the area.
function(polis_unit_tests area library)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${area}/*.cpp)
  if(ARGN)
    set(sources)
    foreach(name ${ARGN})
      list(APPEND sources ${CMAKE_CURRENT_SOURCE_DIR}/unit/${area}/${name}.cpp)
    endforeach()
  endif()
  foreach(source ${sources})
    get_filename_component(name ${source} NAME_WE)
    set(target test_${area}_${name})
    add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE ${library} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${target} PRIVATE
      POLIS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
      POLIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    # gtest_discover_tests flattens a LABELS list to its first item, so the area label is
    # applied by an include file that runs after discovery.
    if(POLIS_SANITIZE)
      gtest_discover_tests(${target} TEST_LIST ${target}_tests DISCOVERY_TIMEOUT 60 PROPERTIES
        ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_suppressions.txt")
    else()
      gtest_discover_tests(${target} TEST_LIST ${target}_tests DISCOVERY_TIMEOUT 60)
    endif()
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake
      "set_tests_properties(\${${target}_tests} PROPERTIES LABELS \"unit;${area}\")\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake)
  endforeach()
endfunction()

polis_unit_tests(importers polis_importers)
polis_unit_tests(city polis_city)
polis_unit_tests(grammar polis_grammar)
polis_unit_tests(environment polis_environment)
polis_unit_tests(support polis_support)
if(NOT POLIS_TSAN)
  polis_unit_tests(traffic polis_traffic)
endif()
if(POLIS_TSAN)
  # The loads whose threads hand work to each other (tile streamer, stage threads, the PBF
  # decoder's pool, the baked-tile reader): scripts/tsan.sh.
  polis_unit_tests(scene polis_scene threaded_loads)
elseif(POLIS_WITH_VULKAN AND POLIS_SANITIZE_CPU_ONLY)
  # The engine's CPU side: no device is created by these.
  polis_unit_tests(engine polis_engine camera frame_graph frustum mesh_lod module_options
                   offset_allocator shader_reflection shadow_cascades tonemap)
elseif(POLIS_WITH_VULKAN)
  polis_unit_tests(engine polis_engine)
  polis_unit_tests(scene polis_scene)
  add_subdirectory(image)
  add_subdirectory(viewer)
  # `polis grammar check`: the shipped library is valid (exit 0), a broken file is not (exit 2).
  add_test(NAME cli.grammar_check_library COMMAND polis grammar check ${PROJECT_SOURCE_DIR}/grammar/library)
  add_test(NAME cli.grammar_check_invalid
           COMMAND sh -c "$<TARGET_FILE:polis> grammar check \"$1\"; test $? -eq 2" sh
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/grammar/invalid/recursion.fgr)
  set_tests_properties(cli.grammar_check_library cli.grammar_check_invalid PROPERTIES LABELS "unit;grammar")
endif()
if(NOT POLIS_TSAN)
  add_subdirectory(fuzz)
endif()
