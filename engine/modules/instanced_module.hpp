#pragma once
// Instanced opaque models (trees, furniture): per model one vertex buffer, an index buffer with
// its distance levels (engine/mesh_lod.hpp) and an instance buffer. Each frame the cull pass
// (engine/gpu_cull.hpp) sorts the visible instances into one compacted list per level, and the
// depth prepass and the colour pass draw each level with one instanced indirect draw.
// Without culling (FrameOptions::cull false) every instance is drawn at level 0.
// shaders/instanced.vert places each instance; mesh.frag shades it.
#include <glm/vec3.hpp>
#include <memory>
#include <span>

#include "engine/input/mesh.hpp"
#include "engine/module_registry.hpp"
#include "engine/modules/module_slot.hpp"
#include "engine/render_module.hpp"

namespace polis {

// One placed copy of an instanced model.
struct InstancePlacement {
  glm::vec3 position{0};       // local metres: where the model's origin (its base) goes
  float height_m = 1;          // vertical scale
  float horizontal_scale_m = 1;  // scale across
  float rotation_rad = 0;      // about +Z
  float pitch_rad = 0;         // nose (+X) up, before the rotation: vehicles on a slope
};

// A model drawn many times (trees): MeshVertex geometry normalised to a base at the origin,
// 1 unit tall, Z-up; uv and object are ignored. The spans need only stay valid during
// InstancesModule::set.
struct InstancedMesh {
  std::span<const MeshVertex> vertices;
  std::span<const uint32_t> indices;
  std::span<const InstancePlacement> instances;
  // Beyond these distances (m, eye to the instance's bounds) the renderer draws the mesh's
  // simplified levels 1 and 2 (engine/mesh_lod.hpp, built at InstancesModule::set).
  float lod_distances_m[2] = {120, 300};
};

// Uploads through gpu.staging without waiting; `meshes` need only stay valid during the call.
// Meshes with no triangles or no instances are skipped. gpu must outlive the module.
std::unique_ptr<RenderModule> createInstancedModule(GpuContext& gpu, const char* name,
                                                    std::span<const InstancedMesh> meshes);

// Every instanced model of the scene (trees, furniture): one instanced draw per mesh.
class InstancesModule final : public ModuleSlot {
 public:
  static constexpr ModuleRegistration kRegistration{"trees", draw_order::kInstances};
  explicit InstancesModule(GpuContext& gpu) : ModuleSlot(gpu, kRegistration.name.data()) {}
  // Replaces every instanced model with `meshes`; an empty span removes them.
  void set(std::span<const InstancedMesh> meshes);
};

}  // namespace polis
