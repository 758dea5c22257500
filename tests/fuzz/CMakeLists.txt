# Fuzz targets, one per reader of untrusted bytes (every new reader lands with its target and
# seed corpus). Each is also a CTest:
# - in the sanitize build (preset "sanitize", clang; every library instrumented, see the top
#   CMakeLists.txt) a libFuzzer binary that replays its committed corpus once (-runs=0) under
#   ASan + UBSan and fails below its coverage floor in coverage_floors.txt (replay.sh);
# - elsewhere linked with a replay driver that runs the corpus and 300 deterministic mutations.
# Campaigns: scripts/fuzz.sh TARGET MINUTES (new corpus entries and crashes kept in place).
function(polis_fuzz_target name library)
  set(target fuzz_${name})
  add_executable(${target} fuzz_${name}.cpp ${ARGN})
  target_link_libraries(${target} PRIVATE ${library})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(POLIS_SANITIZE)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    add_test(NAME fuzz.${name}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/replay.sh $<TARGET_FILE:${target}> ${corpus}
                     ${name} ${CMAKE_CURRENT_SOURCE_DIR}/coverage_floors.txt)
  else()
    target_sources(${target} PRIVATE fuzz_driver.cpp)
    set(mutations 300)
    if(DEFINED fuzz_mutations_${name})
      set(mutations ${fuzz_mutations_${name}})
    endif()
    add_test(NAME fuzz.${name} COMMAND ${target} ${corpus} ${mutations})
  endif()
  set_tests_properties(fuzz.${name} PROPERTIES LABELS "unit;fuzz" TIMEOUT 120)
endfunction()

# A mutated SRTM tile is a full 1201 x 1201 raster through GDAL: fewer of them.
set(fuzz_mutations_dem 60)

polis_fuzz_target(tag_values polis_importers)
polis_fuzz_target(osm_xml polis_importers)
polis_fuzz_target(osm_pbf polis_importers)
polis_fuzz_target(facade_asset_gltf polis_importers)
polis_fuzz_target(gltf_model polis_importers)
polis_fuzz_target(dem polis_importers)
polis_fuzz_target(grammar polis_grammar)
polis_fuzz_target(open_meteo polis_environment)
polis_fuzz_target(traffic_counts polis_traffic)
polis_fuzz_target(net_location polis_traffic)
polis_fuzz_target(way_counts polis_traffic)
polis_fuzz_target(baked_tile polis_city)
if(POLIS_WITH_VULKAN)
  polis_fuzz_target(scene_toml polis_scene)
  # The camera-path reader lives with the fly command; its one file is enough here.
  polis_fuzz_target(camera_path polis_engine ${PROJECT_SOURCE_DIR}/apps/fly/camera_path.cpp)
  target_link_libraries(fuzz_camera_path PRIVATE polis_support)
endif()
