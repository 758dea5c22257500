#pragma once
// Ground: one flat quad under the city, a stand-in until the terrain module exists.
#include <glm/vec3.hpp>
#include <memory>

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

}  // namespace polis
