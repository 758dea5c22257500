#pragma once
// Ground: one flat quad under the city, where there is no terrain.
#include <glm/vec3.hpp>
#include <memory>

#include "engine/module_registry.hpp"
#include "engine/modules/module_slot.hpp"
#include "engine/render_module.hpp"

namespace polis {

// Slightly below z = 0 so building bases (at z = 0) never z-fight with it.
inline constexpr float kGroundZ = -0.05f;
// The quad reaches this far past the city bounds, at least: far enough that its edge sits in
// the haze near the horizon for views inside the city.
inline constexpr float kGroundMarginM = 2000.0f;

// Quad covering [bounds_min, bounds_max] in x/y plus a margin of max(kGroundMarginM, the city's
// larger extent). gpu must outlive the module.
std::unique_ptr<RenderModule> createGroundModule(GpuContext& gpu, const glm::vec3& bounds_min,
                                                 const glm::vec3& bounds_max);

// The quad over a box that may change often while a city streams in: the quad is rebuilt
// once per frame at most, when the box changed since (update()), not once per streamed piece.
class FlatGroundModule final : public ModuleSlot {
 public:
  static constexpr ModuleRegistration kRegistration{"ground", draw_order::kFlatGround};
  explicit FlatGroundModule(GpuContext& gpu) : ModuleSlot(gpu, kRegistration.name.data()) {}
  void cover(const glm::vec3& bounds_min, const glm::vec3& bounds_max);
  void update() override;

 private:
  glm::vec3 min_{0}, max_{0};
  bool stale_ = false;
};

}  // namespace polis
