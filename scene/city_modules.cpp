#include "scene/city_modules.hpp"

#include <glm/common.hpp>

#include "engine/memory.hpp"
#include "engine/modules/buildings_module.hpp"
#include "engine/modules/facade_module.hpp"
#include "engine/modules/ground_layers_module.hpp"
#include "engine/modules/ground_module.hpp"
#include "engine/modules/terrain_module.hpp"

namespace polis {
namespace {

// The flat quad covers the buildings and the ground layers (which reach beyond them); with no
// building yet, the origin. A replaced tile never shrinks it, so it depends only on what was
// ever uploaded since beginBuildings.
void coverFlatGround(Renderer& renderer) {
  if (!renderer.module<TerrainModule>().empty()) return;
  GrowingBounds city = renderer.module<BuildingsModule>().bounds();
  const GrowingBounds& walls = renderer.module<FacadeModule>().bounds();
  if (!walls.empty()) {
    city.add(walls.min);
    city.add(walls.max);
  }
  glm::vec3 lo = city.empty() ? glm::vec3(0) : city.min;
  glm::vec3 hi = city.empty() ? glm::vec3(0) : city.max;
  const GroundLayersModule& layers = renderer.module<GroundLayersModule>();
  if (!layers.empty()) {
    lo = glm::min(lo, layers.boundsMin());
    hi = glm::max(hi, layers.boundsMax());
  }
  renderer.module<FlatGroundModule>().cover(lo, hi);
}

}  // namespace

void beginBuildings(Renderer& renderer) {
  renderer.module<BuildingsModule>().clear();
  renderer.module<FacadeModule>().clear();
  coverFlatGround(renderer);
}

void appendBuildings(Renderer& renderer, const BuildingsInput& buildings) {
  renderer.module<BuildingsModule>().append(buildings.mesh);
  renderer.module<FacadeModule>().append(buildings.walls);
  coverFlatGround(renderer);
}

void setBuildings(Renderer& renderer, const BuildingsInput& buildings) {
  beginBuildings(renderer);
  appendBuildings(renderer, buildings);
}

uint64_t setBuildingsPiece(Renderer& renderer, uint64_t key, const BuildingsInput& buildings) {
  uint64_t bytes = 0;
  try {
    bytes = renderer.module<BuildingsModule>().setPiece(key, buildings.mesh);
    bytes += renderer.module<FacadeModule>().setPiece(key, buildings.walls);
  } catch (const GpuMemoryExhausted&) {
    // Roofs without their walls (or the old walls under new roofs) would be a wrong city.
    removeBuildingsPiece(renderer, key);
    throw;
  }
  coverFlatGround(renderer);
  return bytes;
}

void removeBuildingsPiece(Renderer& renderer, uint64_t key) {
  renderer.module<BuildingsModule>().removePiece(key);
  renderer.module<FacadeModule>().removePiece(key);
}

void setGround(Renderer& renderer, const GroundInput& ground) {
  if (ground.terrain) {
    renderer.removeModule(FlatGroundModule::kRegistration.name);
    renderer.module<TerrainModule>().set(*ground.terrain);
  } else {
    renderer.removeModule(TerrainModule::kRegistration.name);
  }
  renderer.module<GroundLayersModule>().set(ground.layers ? *ground.layers : LayeredMeshInput{});
  coverFlatGround(renderer);
}

}  // namespace polis
