# Sun, moon, sky, weather: CPU only (no Vulkan), so the engine and the tests can share it.
# libnova has no pkg-config file or CMake package on Debian 12: found by name.
find_path(NOVA_INCLUDE_DIR libnova/solar.h REQUIRED)
find_library(NOVA_LIBRARY nova REQUIRED)
find_package(CURL REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(polis_environment STATIC
  civil_time.cpp
  celestial.cpp
  sky_model.cpp
  atmosphere.cpp
  weather.cpp
  open_meteo.cpp
)
target_include_directories(polis_environment PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${NOVA_INCLUDE_DIR})
target_link_libraries(polis_environment
  PUBLIC glm::glm
  PRIVATE ${NOVA_LIBRARY} polis_http nlohmann_json::nlohmann_json polis_support)
