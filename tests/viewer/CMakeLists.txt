# polis fly: camera path and camera motion unit tests, and window tests that run the viewer
# under Xvfb (skipped with a message where xvfb-run is missing; scripts/setup.sh installs it).

add_executable(test_viewer_units camera_path_test.cpp fly_controls_test.cpp)
target_link_libraries(test_viewer_units PRIVATE polis_fly GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_viewer_units TEST_LIST test_viewer_units_tests DISCOVERY_TIMEOUT 60)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/test_viewer_units_labels.cmake
  "set_tests_properties(\${test_viewer_units_tests} PROPERTIES LABELS \"unit;viewer\")\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
  ${CMAKE_CURRENT_BINARY_DIR}/test_viewer_units_labels.cmake)

add_executable(test_viewer_window fly_window_test.cpp)
target_link_libraries(test_viewer_window PRIVATE polis_fly GTest::gtest GTest::gtest_main)
target_compile_definitions(test_viewer_window PRIVATE
  POLIS_BINARY="$<TARGET_FILE:polis>"
  POLIS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  POLIS_ACTUAL_DIR="${CMAKE_CURRENT_BINARY_DIR}/actual")
add_dependencies(test_viewer_window polis)
gtest_discover_tests(test_viewer_window PROPERTIES LABELS "image" DISCOVERY_TIMEOUT 60)
