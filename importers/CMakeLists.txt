# Typed records in the local metric frame, and the importers that produce them. No Vulkan.
find_package(GeographicLib REQUIRED)  # Debian's FindGeographicLib.cmake via CMAKE_MODULE_PATH
find_package(EXPAT REQUIRED)
find_package(BZip2 REQUIRED)
find_package(ZLIB REQUIRED)

# Records and diagnostics only: what city/ needs, without the parsers.
add_library(polis_records STATIC diagnostics.cpp)
target_include_directories(polis_records PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(polis_records PUBLIC glm::glm Threads::Threads)

add_library(polis_importers STATIC
  local_frame.cpp
  tag_values.cpp
  footprint_geometry.cpp
  building_parts.cpp
  osm_tags.cpp
  osm_building_handler.cpp
  tag_reading.cpp
  street_tags.cpp
  street_lanes.cpp
  area_tags.cpp
  osm_street_handler.cpp
  osm_tree_handler.cpp
  osm_furniture_handler.cpp
  osm_import.cpp
  osm_facade_tags.cpp
  facade_placement.cpp
)
target_include_directories(polis_importers SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})
if(POLIS_SANITIZE)
  # A third-party finding that is not ours to fix: see the file.
  target_compile_options(polis_importers PRIVATE
    -fsanitize-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer_ignorelist.txt)
endif()
target_link_libraries(polis_importers
  PUBLIC polis_records
  PRIVATE ${GeographicLib_LIBRARIES} EXPAT::EXPAT BZip2::BZip2 ZLIB::ZLIB)
# Shop kinds (grammar/shop_kinds.hpp) decide which shop=* / amenity=* tags make a shop front.
target_link_libraries(polis_importers PRIVATE polis_facade_vocabulary)

# DEMs (SRTM .hgt, GeoTIFF, ASCII grid) through GDAL; GDAL stays private to importers/.
find_package(GDAL CONFIG REQUIRED)
target_sources(polis_importers PRIVATE
  gdal_support.cpp
  dem_void_fill.cpp
  dem_reader.cpp
  dem_mosaic.cpp
  dem_writer.cpp
)
target_link_libraries(polis_importers PRIVATE GDAL::GDAL)

# glTF models (tree meshes) through Debian's shared tinygltf; private to importers/.
find_package(TinyGLTF CONFIG REQUIRED)
target_sources(polis_importers PRIVATE gltf_model.cpp gltf_model_writer.cpp)
target_link_libraries(polis_importers PRIVATE TinyGLTF::TinyGLTF)

# Facade detail assets: glTF meshes in cell space and their TOML catalogue (assets/facade/).
# Vertex materials are grammar::Material ids, checked against grammar/terminal_info.hpp.
find_package(tomlplusplus REQUIRED)
target_sources(polis_importers PRIVATE facade_asset_gltf.cpp facade_assets.cpp)
target_link_libraries(polis_importers PRIVATE tomlplusplus::tomlplusplus)
