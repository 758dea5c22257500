#pragma once
// The common opaque module: one MeshVertex mesh uploaded once, drawn whole with one indexed draw
// in the depth prepass and again in the colour pass. Buildings, terrain and the flat ground are
// instances that differ only in their geometry and fragment shader.
#include <cstdint>
#include <memory>
#include <span>

#include "engine/input/mesh.hpp"
#include "engine/modules/culled_ranges.hpp"
#include "engine/render_module.hpp"

namespace polis {

// Geometry may arrive in pieces (a city streamed while it is generated): each appended piece
// is its own pair of buffers and its own draw, so nothing already uploaded is copied again.
// Keyed pieces (a city tile) can be replaced or removed later; their old buffers are destroyed
// once the staging timeline shows the GPU finished copying into them (no host wait).
// A module with a cull label culls on the GPU (engine/gpu_cull.hpp): each range given with a
// piece (a building) is one object, drawn through vkCmdDrawIndexedIndirectCount in its order.
class StaticMeshModule : public RenderModule {
 public:
  // Uploads through gpu.staging without waiting; `indices` refer to `vertices`; `ranges` of
  // `indices` are culled one by one (indices outside them in ranges of their own; none: the
  // piece is one object).
  virtual void append(std::span<const MeshVertex> vertices, std::span<const uint32_t> indices,
                      std::span<const MeshRange> ranges) = 0;
  // Uploads the piece called `key`, replacing the one of that key (it keeps its place in the
  // draw order); an empty mesh removes it.
  virtual void setPiece(uint64_t key, std::span<const MeshVertex> vertices,
                        std::span<const uint32_t> indices, std::span<const MeshRange> ranges) = 0;
  // Removes the piece called `key`; no-op when there is none.
  virtual void removePiece(uint64_t key) = 0;
  virtual std::size_t pieceCount() const = 0;
  // Buffers replaced or removed but still waiting for their copies to finish.
  virtual std::size_t retiredCount() const = 0;
};

// `name`, `fragment_shader` and `cull_label` must be string literals (kept by pointer); a null
// cull_label: no culling (the flat ground quad). gpu must outlive the module. An empty mesh
// draws nothing. With culling, lod_levels (1 to 3) > 1 gives each range simplified levels at
// upload (engine/range_lod.hpp), drawn by distance (FrameOptions::building_lod_distances_m);
// unculled frames and shadow maps draw level 0.
std::unique_ptr<StaticMeshModule> createStaticMeshModule(GpuContext& gpu, const char* name,
                                                         const char* fragment_shader,
                                                         const char* cull_label,
                                                         std::span<const MeshVertex> vertices = {},
                                                         std::span<const uint32_t> indices = {},
                                                         uint32_t lod_levels = 1);

}  // namespace polis
