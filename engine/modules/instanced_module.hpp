#pragma once
// Instanced opaque models (trees): per model one vertex + index buffer, one instance buffer for
// all of them, and one instanced vkCmdDrawIndexed per model in the depth prepass and again in
// the colour pass. shaders/instanced.vert places each instance; mesh.frag shades it.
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
