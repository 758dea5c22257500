# Small system helpers every layer may use; no dependencies (polis_http: libcurl).
add_library(polis_support STATIC atomic_file.cpp)
target_include_directories(polis_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(polis_support PUBLIC cxx_std_20)

# HTTP GET for the live sources (libcurl), apart so that polis_support stays dependency-free.
find_package(CURL REQUIRED)
add_library(polis_http STATIC http_get.cpp)
target_include_directories(polis_http PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(polis_http PUBLIC cxx_std_20)
target_link_libraries(polis_http PRIVATE CURL::libcurl)
