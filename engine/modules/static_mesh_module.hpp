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
class StaticMeshModule : public RenderModule {
 public:
  // Uploads through gpu.staging without waiting; `indices` refer to `vertices`.
  virtual void append(std::span<const CityVertex> vertices, std::span<const uint32_t> indices) = 0;
};

// `name` and `fragment_shader` must be string literals (kept by pointer). gpu must outlive the
// module. An empty mesh draws nothing.
std::unique_ptr<StaticMeshModule> createStaticMeshModule(GpuContext& gpu, const char* name,
                                                         const char* fragment_shader,
                                                         std::span<const CityVertex> vertices = {},
                                                         std::span<const uint32_t> indices = {});

}  // namespace polis
