find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test file: tests/unit/<target>/<name>.cpp links polis_<target>.
function(polis_unit_tests area library)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${area}/*.cpp)
  foreach(source ${sources})
    get_filename_component(name ${source} NAME_WE)
    set(target test_${area}_${name})
    add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE ${library} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${target} PRIVATE
      POLIS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
      POLIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(${target} PROPERTIES LABELS "unit\;${area}" DISCOVERY_TIMEOUT 60)
  endforeach()
endfunction()

polis_unit_tests(importers polis_importers)
polis_unit_tests(city polis_city)
if(POLIS_WITH_VULKAN)
  polis_unit_tests(engine polis_engine)
  add_subdirectory(image)
endif()
