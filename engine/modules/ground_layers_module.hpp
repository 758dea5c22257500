#pragma once
// Ground layers (a LayeredMeshInput: land use, water, roads, paths, markings and bridges in a
// city), lying a few centimetres above the terrain or the flat ground.
//
// Depth ordering. The layers' height offsets alone cannot keep them apart everywhere: the
// lowest area lies exactly on the ground, area kinds are 0.5 mm apart, and far away at grazing
// angles the depth of two nearly coplanar triangles differs by less than the rasteriser's
// snapping error. So each LayerDraw (one layer and material; the mesh sorts them bottom to
// top) gets its rank r = 1, 2, ... as the draw's instance number, and mesh.vert lifts it
// towards the camera by what a depth bias of constant r * kBiasConstantPerRank and slope
// r * kBiasSlopePerRank would (the slope from the vertex's normal). The same vertex shader
// runs in the depth prepass and the colour pass, so the colour pass's EQUAL test sees exactly
// the depth the prepass wrote and still shades each pixel once. The terrain and the flat
// ground quad draw unlifted (rank 0).
//
// Not the rasteriser's own depth bias: llvmpipe compiles triangle-setup code per set of bias
// factors and keeps 64 such variants; ~30 ranks in two passes overflowed it, and every frame
// then recompiled them, draining the device at each eviction (the whole frame ran ~2x slower).

#include <memory>

#include <glm/vec3.hpp>

#include "engine/input/mesh.hpp"
#include "engine/module_registry.hpp"
#include "engine/modules/module_slot.hpp"
#include "engine/render_module.hpp"

namespace polis {

// Constant lift per rank, in units of the depth format's resolution at the vertex (float
// depth: 2^(exponent - 23)): a relative depth step of ~5e-7 per rank, 1.4 cm at 1 km for the
// top rank of a city's ~30 draws, which no wall or roof can notice.
inline constexpr float kBiasConstantPerRank = 4.0f;
// Slope-scaled lift per rank, in pixels' worth of the triangle's depth change: above the
// sub-pixel snapping error (1/256 px) that separates two coplanar triangles' depths; the top
// rank moves by well under a pixel's worth of depth, so ground never shows through the foot
// of a wall.
inline constexpr float kBiasSlopePerRank = 1.0f / 64.0f;

// Uploads layers.vertices and layers.indices through gpu.staging. gpu must outlive the module.
std::unique_ptr<RenderModule> createGroundLayersModule(GpuContext& gpu,
                                                       const LayeredMeshInput& layers);

class GroundLayersModule final : public ModuleSlot {
 public:
  static constexpr ModuleRegistration kRegistration{"ground layers", draw_order::kGroundLayers};
  explicit GroundLayersModule(GpuContext& gpu) : ModuleSlot(gpu, kRegistration.name.data()) {}
  // Replaces the layers; no index: none.
  void set(const LayeredMeshInput& layers);
  // The bounds of the layers last set (meaningful unless empty()).
  glm::vec3 boundsMin() const { return bounds_min_; }
  glm::vec3 boundsMax() const { return bounds_max_; }

 private:
  glm::vec3 bounds_min_{0}, bounds_max_{0};
};

}  // namespace polis
