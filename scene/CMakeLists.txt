# The scene runtime: a scene (whole file, streamed tiles, baked tiles) turned into GPU-resident
# content for every command that draws or bakes: scene files and data paths, the stage
# pipeline (city_loader, tile_streamer), residency of baked tiles (tile_loader), facade shader
# assembly, lights and the models of trees and furniture. Commands (apps/) only call it.
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(polis_scene STATIC
  scene_file.cpp
  city_inputs.cpp
  city_modules.cpp
  traffic_view.cpp
  lane_fit.cpp
  vehicle_models.cpp
  data_paths.cpp
  memory_usage.cpp
  session.cpp
  city_loader.cpp
  tile_streamer.cpp
  stage_report.cpp
  city_lights.cpp
  solid_model.cpp
  tree_models.cpp
  furniture_models.cpp
  facade_shader.cpp
  facade_budget.cpp
  gpu_city.cpp
  baked_city.cpp
  tile_loader.cpp
  tile_reader.cpp
  tile_manifest.cpp
)
target_include_directories(polis_scene PUBLIC ${PROJECT_SOURCE_DIR})
# Data, scenes and grammars are also found beside the sources (a build tree run in place).
target_compile_definitions(polis_scene PRIVATE POLIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(polis_scene
  PUBLIC polis_engine polis_grammar polis_city polis_importers polis_support polis_traffic
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
