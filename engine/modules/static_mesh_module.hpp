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

// `name` and `fragment_shader` must be string literals (kept by pointer). Uploads through
// gpu.staging; gpu must outlive the module. An empty mesh draws nothing.
std::unique_ptr<RenderModule> createStaticMeshModule(GpuContext& gpu, const char* name,
                                                     const char* fragment_shader,
                                                     std::span<const CityVertex> vertices,
                                                     std::span<const uint32_t> indices);

}  // namespace polis
