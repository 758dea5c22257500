#pragma once
// The glow of lit lamp heads (shaders/lamp_glow.*): sprites from the lights the frame switched
// on (LightClusters::glowBuffer), drawn in the transparent pass.
#include <memory>

#include "engine/render_module.hpp"

namespace polis {

struct GpuContext;
class LightClusters;

// `lights` must outlive the module.
std::unique_ptr<RenderModule> createLampGlowModule(GpuContext& gpu, const LightClusters& lights);

}  // namespace polis
