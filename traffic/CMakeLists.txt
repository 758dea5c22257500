# Traffic: SUMO's network built from the scene's OSM extract, demand, and the simulation in
# process through libsumo. Needs Debian's sumo and sumo-tools (scripts/setup.sh).
find_package(GeographicLib REQUIRED)
find_package(EXPAT REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(BZip2 REQUIRED)
find_package(ZLIB REQUIRED)
find_library(LIBSUMOCPP sumocpp REQUIRED)
find_library(LIBTRACICPP tracicpp REQUIRED)
find_path(LIBSUMO_INCLUDE_DIR libsumo/libsumo.h REQUIRED)

add_library(polis_traffic STATIC
  sumo_tools.cpp
  sumo_network.cpp
  net_projection.cpp
  net_edges.cpp
  demand.cpp
  traffic_simulation.cpp
  traffic_snapshot.cpp
  calibration.cpp
  way_counts.cpp
  live_counts.cpp
  stepping_libsumo.cpp
  stepping_libtraci.cpp
)
target_include_directories(polis_traffic PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(polis_traffic SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS} ${LIBSUMO_INCLUDE_DIR})
target_compile_features(polis_traffic PUBLIC cxx_std_20)
target_link_libraries(polis_traffic
  PUBLIC polis_importers polis_http glm::glm
  PRIVATE polis_support nlohmann_json::nlohmann_json ${LIBSUMOCPP} ${GeographicLib_LIBRARIES} EXPAT::EXPAT BZip2::BZip2 ZLIB::ZLIB
          Threads::Threads)

# libtraci in a process of its own (traci_probe.cpp): beside libsumo its calls skip the socket.
add_executable(polis-traci-probe traci_probe.cpp)
target_include_directories(polis-traci-probe PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(polis-traci-probe SYSTEM PRIVATE ${LIBSUMO_INCLUDE_DIR})
target_link_libraries(polis-traci-probe PRIVATE ${LIBTRACICPP})
target_compile_features(polis-traci-probe PRIVATE cxx_std_20)
target_compile_definitions(polis_traffic PRIVATE POLIS_TRACI_PROBE="$<TARGET_FILE:polis-traci-probe>")
add_dependencies(polis_traffic polis-traci-probe)

# One simulation in a process of its own (traffic_snapshot.hpp): SUMO's failed assertions abort
# only it.
add_executable(polis-sumo-snapshot snapshot_main.cpp)
target_link_libraries(polis-sumo-snapshot PRIVATE polis_traffic)
target_compile_definitions(polis_traffic PRIVATE POLIS_SUMO_SNAPSHOT="$<TARGET_FILE:polis-sumo-snapshot>")
