#pragma once
// Buildings: the city mesh's walls and roofs, all drawn with one indexed draw.
// One draw for the whole mesh: no culling yet, so per-building draws would only cost.
#include <memory>

#include "city/city_mesh.hpp"
#include "engine/render_module.hpp"

namespace polis {

// Uploads mesh.vertices and mesh.indices through gpu.staging. gpu must outlive the module.
std::unique_ptr<RenderModule> createBuildingsModule(GpuContext& gpu, const CityMesh& mesh);

}  // namespace polis
