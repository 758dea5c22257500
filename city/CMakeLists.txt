# Procedural city generation from records: walls with facade frames, roofs. No Vulkan.
find_package(CGAL REQUIRED)

add_library(polis_city STATIC
  building_spec.cpp
  city_builder.cpp
  wall_attributes.cpp
  window_lights.cpp
  height_estimator.cpp
  roof_inference.cpp
  footprint.cpp
  triangulate.cpp
  slice_mesh.cpp
  roof_flat.cpp
  roof_profile.cpp
  roof_skeleton.cpp
  roof_round.cpp
  vegetation.cpp
  tree_mesh.cpp
  street_furniture.cpp
  furniture_mesh.cpp
  furniture_assets.cpp
  furniture_catalogue.cpp
  wall_quads.cpp
  opening_hours.cpp
  light_sources.cpp
  street_lamps.cpp
  lamp_schedule.cpp
  shop_lights.cpp
  tile_file.cpp
  building_bounds.cpp
)
target_include_directories(polis_city PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(polis_city PUBLIC polis_records polis_grammar PRIVATE CGAL::CGAL)
# The furniture catalogue is TOML, like the scene files.
find_package(tomlplusplus REQUIRED)
target_link_libraries(polis_city PRIVATE tomlplusplus::tomlplusplus)

# Terrain ground mesh from DEMs (importers/dem_reader.hpp); ground layers fitted onto it.
target_sources(polis_city PRIVATE terrain.cpp terrain_drape.cpp)
target_link_libraries(polis_city PUBLIC polis_importers)

# Ground layers: streets, markings, land use and water (Clipper offsets and unions).
find_library(POLYCLIPPING_LIBRARY polyclipping REQUIRED)
target_sources(polis_city PRIVATE
  polyline.cpp
  street_graph.cpp
  ground_clip.cpp
  ground_materials.cpp
  ground_mesh_builder.cpp
  ground_bridges.cpp
  ground_markings.cpp
  ground_arrows.cpp
  coastline.cpp
  ground_surfaces.cpp
  ground_layers.cpp
)
target_link_libraries(polis_city PRIVATE ${POLYCLIPPING_LIBRARY})
target_sources(polis_city PRIVATE city_tiles.cpp)  # tile streaming (scene/tile_streamer)
# Facade detail assets (assets/facade/) and the shop sign icon atlas, generated on the CPU.
target_sources(polis_city PRIVATE
  facade_asset_builder.cpp
  facade_asset_openings.cpp
  facade_asset_trim.cpp
  facade_asset_generator.cpp
  shop_icon_atlas.cpp
  shop_icon_shapes.cpp
)
