#pragma once
// Rain and snow in the air, for frames whose FrameOptions::atmosphere has precipitation: in
// the transparent pass, camera-relative rain streaks or snowflakes, blended over the image and
// depth-tested against the city (shaders/precipitation.*).
#include <memory>

#include "engine/render_module.hpp"

namespace polis {

std::unique_ptr<RenderModule> createPrecipitationModule(GpuContext& gpu);

}  // namespace polis
