# Image tests: lavapipe renders of hand-written scenes and Aachen against golden PNGs,
# always with Vulkan validation on. Goldens change only through scripts/update-goldens.sh.

add_executable(test_image_render image_render_test.cpp golden.cpp)
target_link_libraries(test_image_render PRIVATE polis_app GTest::gtest GTest::gtest_main)
target_compile_definitions(test_image_render PRIVATE
  POLIS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  POLIS_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
  POLIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  POLIS_ACTUAL_DIR="${CMAKE_CURRENT_BINARY_DIR}/actual")
gtest_discover_tests(test_image_render PROPERTIES LABELS "image" DISCOVERY_TIMEOUT 60)

add_executable(test_image_cli cli_test.cpp)
target_link_libraries(test_image_cli PRIVATE GTest::gtest GTest::gtest_main)
target_compile_definitions(test_image_cli PRIVATE
  POLIS_BINARY="$<TARGET_FILE:polis>"
  POLIS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  POLIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  POLIS_ACTUAL_DIR="${CMAKE_CURRENT_BINARY_DIR}/actual")
add_dependencies(test_image_cli polis)
gtest_discover_tests(test_image_cli PROPERTIES LABELS "image" DISCOVERY_TIMEOUT 60)

# Tile streaming: the parser hands tiles over while reading; the final image equals the
# whole-file load's.
add_executable(test_image_tile_stream tile_stream_test.cpp)
target_link_libraries(test_image_tile_stream PRIVATE polis_app GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_image_tile_stream PROPERTIES LABELS "image" DISCOVERY_TIMEOUT 60)

# Grammar facades: GPU terminals equal the CPU evaluator's per pixel, doors at OSM entrances,
# goldens near and far.
add_executable(test_image_facades facade_render_test.cpp facade_proxy_test.cpp facade_bake_test.cpp golden.cpp)
target_link_libraries(test_image_facades PRIVATE polis_app GTest::gtest GTest::gtest_main)
target_compile_definitions(test_image_facades PRIVATE
  POLIS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  POLIS_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
  POLIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  POLIS_ACTUAL_DIR="${CMAKE_CURRENT_BINARY_DIR}/actual")
gtest_discover_tests(test_image_facades PROPERTIES LABELS "image" DISCOVERY_TIMEOUT 60)

# Night lights: clustered Forward+ equals brute force, light sources of a hand-written scene.
add_executable(test_image_lights lights_render_test.cpp)
target_link_libraries(test_image_lights PRIVATE polis_app GTest::gtest GTest::gtest_main)
target_compile_definitions(test_image_lights PRIVATE
  POLIS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  POLIS_ACTUAL_DIR="${CMAKE_CURRENT_BINARY_DIR}/actual")
gtest_discover_tests(test_image_lights PROPERTIES LABELS "image" DISCOVERY_TIMEOUT 60)

# Sun, sky and weather: day/dusk/night ordering, the sun's disc, each weather state its own.
add_executable(test_image_environment environment_render_test.cpp)
target_link_libraries(test_image_environment PRIVATE polis_app GTest::gtest GTest::gtest_main)
target_compile_definitions(test_image_environment PRIVATE
  POLIS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  POLIS_ACTUAL_DIR="${CMAKE_CURRENT_BINARY_DIR}/actual")
gtest_discover_tests(test_image_environment PROPERTIES LABELS "image" DISCOVERY_TIMEOUT 60)

# `polis render --weather live` against a local HTTP server: weather line, fallback, exit codes.
add_executable(test_image_weather_cli weather_cli_test.cpp)
target_link_libraries(test_image_weather_cli PRIVATE GTest::gtest GTest::gtest_main)
target_compile_definitions(test_image_weather_cli PRIVATE
  POLIS_BINARY="$<TARGET_FILE:polis>"
  POLIS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  POLIS_ACTUAL_DIR="${CMAKE_CURRENT_BINARY_DIR}/actual")
add_dependencies(test_image_weather_cli polis)
gtest_discover_tests(test_image_weather_cli PROPERTIES LABELS "image" DISCOVERY_TIMEOUT 60)

# GPU culling: counts against the CPU frustum reference, culled frames equal --no-cull frames
# (whole-file cities, streamed and baked tiles, facade detail, trees).
add_executable(test_image_cull cull_render_test.cpp cull_streaming_test.cpp)
target_link_libraries(test_image_cull PRIVATE polis_app GTest::gtest GTest::gtest_main)
target_compile_definitions(test_image_cull PRIVATE
  POLIS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(test_image_cull PROPERTIES LABELS "image" DISCOVERY_TIMEOUT 60)

# Baked tiles: bake -> load is lossless, the image from tiles equals the direct render, damaged
# tile files are named and left out.
add_executable(test_image_tile_bake tile_bake_test.cpp tile_shard_test.cpp)
target_link_libraries(test_image_tile_bake PRIVATE polis_app GTest::gtest GTest::gtest_main)
target_compile_definitions(test_image_tile_bake PRIVATE
  POLIS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(test_image_tile_bake PROPERTIES LABELS "image" DISCOVERY_TIMEOUT 60)

# Faults: a full disk while writing images and tiles, a bake killed half-way.
add_executable(test_image_faults fault_test.cpp)
target_link_libraries(test_image_faults PRIVATE GTest::gtest GTest::gtest_main)
target_compile_definitions(test_image_faults PRIVATE
  POLIS_BINARY="$<TARGET_FILE:polis>"
  POLIS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
add_dependencies(test_image_faults polis)
gtest_discover_tests(test_image_faults PROPERTIES LABELS "image" DISCOVERY_TIMEOUT 60)

# Traffic: SUMO's vehicles drawn on a hand-written street scene.
add_executable(test_image_traffic traffic_render_test.cpp)
target_link_libraries(test_image_traffic PRIVATE polis_app GTest::gtest GTest::gtest_main)
target_compile_definitions(test_image_traffic PRIVATE POLIS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(test_image_traffic PROPERTIES LABELS "image" DISCOVERY_TIMEOUT 60)
