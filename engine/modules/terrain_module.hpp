#pragma once
// Terrain: a relief in chunks (each chunk one object of a MeshInput), in place of the flat
// ground quad. All chunks share one vertex and one index buffer; each frame, prepare() culls every chunk's
// bounds against the view frustum on the GPU (engine/gpu_cull.hpp) and both passes draw the
// visible chunks through one vkCmdDrawIndexedIndirectCount. FrameResult::culling reports
// "terrain chunks" drawn of all. Shaded with per-vertex albedo (grass to bare soil by slope, sea painted by the
// loader).
#include <memory>

#include "engine/input/mesh.hpp"
#include "engine/module_registry.hpp"
#include "engine/modules/module_slot.hpp"
#include "engine/render_module.hpp"

namespace polis {

class TerrainModule final : public ModuleSlot {
 public:
  static constexpr ModuleRegistration kRegistration{"terrain", draw_order::kTerrain};
  explicit TerrainModule(GpuContext& gpu) : ModuleSlot(gpu, kRegistration.name.data()) {}
  // Replaces the relief; each of terrain.objects is a chunk. Uploads through gpu.staging.
  void set(const MeshInput& terrain);
};

// Uploads the mesh through gpu.staging; each of terrain.objects is a chunk. gpu must outlive
// the module.
std::unique_ptr<RenderModule> createTerrainModule(GpuContext& gpu, const MeshInput& terrain);

}  // namespace polis
