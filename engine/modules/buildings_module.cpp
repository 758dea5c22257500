#include "engine/modules/buildings_module.hpp"

#include "engine/modules/static_mesh_module.hpp"

namespace polis {

std::unique_ptr<RenderModule> createBuildingsModule(GpuContext& gpu, const CityMesh& mesh) {
  return createStaticMeshModule(gpu, "buildings", "mesh.frag", mesh.vertices, mesh.indices);
}

}  // namespace polis
