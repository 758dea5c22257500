#pragma once
// Terrain: the DEM relief as TerrainChunks (city/terrain.hpp), in place of the flat ground quad.
// All chunks share one vertex and one index buffer; each frame, prepare() culls every chunk's
// bounds against the view frustum on the GPU (engine/gpu_cull.hpp) and both passes draw the
// visible chunks through one vkCmdDrawIndexedIndirectCount. FrameResult::culling reports
// "terrain chunks" drawn of all. Shaded with per-vertex albedo (grass to bare soil by slope, sea painted by the
// loader).
#include <memory>
#include <vector>

#include "city/terrain.hpp"
#include "engine/render_module.hpp"

namespace polis {

// Uploads every chunk through gpu.staging. gpu must outlive the module.
std::unique_ptr<RenderModule> createTerrainModule(GpuContext& gpu,
                                                  const std::vector<TerrainChunk>& chunks);

}  // namespace polis
