#pragma once
// Instanced opaque models (trees, furniture): per model one vertex buffer, an index buffer with
// its distance levels (engine/mesh_lod.hpp) and an instance buffer. Each frame the cull pass
// (engine/gpu_cull.hpp) sorts the visible instances into one compacted list per level, and the
// depth prepass and the colour pass draw each level with one instanced indirect draw.
// Without culling (FrameOptions::cull false) every instance is drawn at level 0.
// shaders/instanced.vert places each instance; mesh.frag shades it.
#include <memory>
#include <span>

#include "engine/render_module.hpp"
#include "engine/renderer.hpp"

namespace polis {

// Uploads through gpu.staging without waiting; `meshes` need only stay valid during the call.
// Meshes with no triangles or no instances are skipped. gpu must outlive the module.
std::unique_ptr<RenderModule> createInstancedModule(GpuContext& gpu, const char* name,
                                                    std::span<const InstancedMesh> meshes);

}  // namespace polis
