#!/usr/bin/env bash
# Installs every Debian package Polis needs to build, test and render headless (lavapipe).
# Idempotent: packages already present are skipped without touching apt.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  # Vulkan: loader, headers, lavapipe (CPU device for CI), validation layers, shader compiler
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  glslang-tools glslang-dev spirv-tools
  # the sanitizer build of the unit tests and fuzz targets (preset "sanitize")
  clang libclang-rt-14-dev
  # descriptor set layouts from the shaders' SPIR-V (engine/shader_reflection)
  libspirv-cross-c-shared-dev
  # OSM import
  libosmium2-dev libprotozero-dev libexpat1-dev libbz2-dev zlib1g-dev liblz4-dev
  # geometry, projections, maths
  libgeographiclib-dev libcgal-dev libgmp-dev libmpfr-dev libglm-dev libpolyclipping-dev
  # elevation models (SRTM .hgt, GeoTIFF, ASCII grid)
  libgdal-dev
  # images, text, windowing, config, CLI, tests
  libopenimageio-dev openimageio-tools libstb-dev libglfw3-dev
  libtomlplusplus-dev libcli11-dev libgtest-dev nlohmann-json3-dev
  # glTF models (trees)
  libtinygltf-dev
  # sun and moon positions, weather service client
  libnova-dev libcurl4-openssl-dev
  # traffic: SUMO's netconvert, libsumo (libsumocpp) and its tools (randomTrips.py, and
  # routeSampler.py, which needs numpy)
  sumo sumo-tools python3-numpy
  # fly-through viewer (ImGui panel) and its tests under a virtual X server; mesh simplification for LOD
  libimgui-dev xvfb xauth libmeshoptimizer-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "setup: installing ${#missing[@]} packages: ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq "${missing[@]}"
else
  echo "setup: all ${#packages[@]} packages present"
fi
