cmake_minimum_required(VERSION 3.25)
project(polis VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(POLIS_WITH_VULKAN "Build the Vulkan engine, the polis app and image tests" ON)
option(POLIS_BUILD_TESTS "Build the test suite" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# One clang build for the unit tests and the fuzz targets (preset "sanitize"): AddressSanitizer
# and UndefinedBehaviorSanitizer on every target, and libFuzzer's coverage instrumentation
# (fuzzer-no-link) on every project library, so campaigns see the code they fuzz. Header-only
# third-party code (libosmium, glm, toml++, nlohmann-json) is compiled into our objects and so
# instrumented too; shared libraries (GDAL, expat, CGAL's GMP) are not.
option(POLIS_SANITIZE "ASan + UBSan + fuzzing coverage on every target (clang only)" OFF)
if(POLIS_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "POLIS_SANITIZE needs clang (the sanitize preset sets it)")
  endif()
  # vptr checks need RTTI of every polymorphic class; Debian's glslang is built without it.
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize=vptr
                      -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(POLIS_SANITIZED=1)  # tests/support/time_limits.hpp
endif()
option(POLIS_TSAN "ThreadSanitizer on every target (clang only): the threaded loads' tests" OFF)
if(POLIS_TSAN)
  if(POLIS_SANITIZE)
    message(FATAL_ERROR "POLIS_TSAN and POLIS_SANITIZE exclude each other")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
  add_compile_definitions(POLIS_SANITIZED=1)
endif()
# With the sanitizers: the libraries, the unit tests that need no device and the fuzz targets,
# not the app, the image tests or the viewer (lavapipe under ASan would take the CI's time).
option(POLIS_SANITIZE_CPU_ONLY "Only what runs without a Vulkan device (with POLIS_SANITIZE)" OFF)

list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)

find_package(Threads REQUIRED)
find_package(glm REQUIRED)

# Targets follow folders; dependencies point one way:
# apps -> scene -> engine, city -> importers, grammar -> (libraries); engine -> environment;
# support (system helpers) below all of them
add_subdirectory(support)
add_subdirectory(importers)
add_subdirectory(grammar)
add_subdirectory(city)
add_subdirectory(environment)
add_subdirectory(traffic)
if(POLIS_WITH_VULKAN)
  add_subdirectory(shaders)
  add_subdirectory(engine)
  add_subdirectory(scene)
  if(NOT POLIS_SANITIZE_CPU_ONLY)
    add_subdirectory(apps)
  endif()
endif()

include(cmake/layering.cmake)
polis_check_layering()

if(POLIS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

add_custom_target(format
  COMMAND sh -c "git ls-files '*.cpp' '*.hpp' | xargs clang-format -i"
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  COMMENT "clang-format on tracked sources")
