#pragma once
// The common opaque module: one CityVertex mesh uploaded once, drawn whole with one indexed draw
// in the depth prepass and again in the colour pass. Buildings, terrain and the flat ground are
// instances that differ only in their geometry and fragment shader.
#include <cstdint>
#include <memory>
#include <span>

#include "city/city_mesh.hpp"
#include "engine/render_module.hpp"

namespace polis {

// Geometry may arrive in pieces (a city streamed while it is generated): each appended piece
// is its own pair of buffers and its own draw, so nothing already uploaded is copied again.
// Keyed pieces (a city tile) can be replaced or removed later; their old buffers are destroyed
// once the staging timeline shows the GPU finished copying into them (no host wait).
class StaticMeshModule : public RenderModule {
 public:
  // Uploads through gpu.staging without waiting; `indices` refer to `vertices`.
  virtual void append(std::span<const CityVertex> vertices, std::span<const uint32_t> indices) = 0;
  // Uploads the piece called `key`, replacing the one of that key (it keeps its place in the
  // draw order); an empty mesh removes it.
  virtual void setPiece(uint64_t key, std::span<const CityVertex> vertices,
                        std::span<const uint32_t> indices) = 0;
  // Removes the piece called `key`; no-op when there is none.
  virtual void removePiece(uint64_t key) = 0;
  virtual std::size_t pieceCount() const = 0;
  // Buffers replaced or removed but still waiting for their copies to finish.
  virtual std::size_t retiredCount() const = 0;
};

// `name` and `fragment_shader` must be string literals (kept by pointer). gpu must outlive the
// module. An empty mesh draws nothing.
std::unique_ptr<StaticMeshModule> createStaticMeshModule(GpuContext& gpu, const char* name,
                                                         const char* fragment_shader,
                                                         std::span<const CityVertex> vertices = {},
                                                         std::span<const uint32_t> indices = {});

}  // namespace polis
