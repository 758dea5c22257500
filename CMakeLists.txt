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

list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)

find_package(Threads REQUIRED)
find_package(glm REQUIRED)

# Targets follow folders; dependencies point one way:
# apps -> scene -> engine, city -> importers, grammar -> (libraries); engine -> environment
add_subdirectory(importers)
add_subdirectory(grammar)
add_subdirectory(city)
add_subdirectory(environment)
if(POLIS_WITH_VULKAN)
  add_subdirectory(shaders)
  add_subdirectory(engine)
  add_subdirectory(scene)
  add_subdirectory(apps)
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
