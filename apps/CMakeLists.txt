# The `polis` commands: arguments in, scene/ and engine/ called, output written. polis_app
# holds everything but main() so image tests drive the same code.
# pkg-config rather than OpenImageIO's CMake package: Debian's exports an include path into
# OpenCV that only exists when libopencv-dev happens to be installed.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(polis_app STATIC
  bench_command.cpp
  light_bench.cpp
  traffic_bench.cpp
  sim_command.cpp
  flight_bench.cpp
  bench_plot.cpp
  eval_command.cpp
  image_output.cpp
  render_command.cpp
  environment_args.cpp
  grammar_command.cpp
  assets_command.cpp
  asset_preview.cpp
  bake_command.cpp
)
target_include_directories(polis_app PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(polis_app PRIVATE POLIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(polis_app
  PUBLIC polis_scene PkgConfig::OIIO
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)

add_executable(polis main.cpp)
add_dependencies(polis polis-sumo-snapshot)  # the traffic of a render runs in it
target_link_libraries(polis PRIVATE polis_app CLI11::CLI11)

# polis fly: the viewer. GLFW for the window; Dear ImGui from Debian's libimgui-dev, whose
# static library already holds the GLFW and Vulkan backends, built from the same 1.86 sources
# as /usr/include/imgui/backends (no copies of them here).
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(polis_fly STATIC
  fly/camera_path.cpp
  fly/fly_controls.cpp
  fly/fly_ui.cpp
  fly/fly_command.cpp
)
target_link_libraries(polis_fly
  PUBLIC polis_app
  PRIVATE PkgConfig::GLFW PkgConfig::IMGUI nlohmann_json::nlohmann_json)
target_link_libraries(polis PRIVATE polis_fly)
