#pragma once
// The sky and the weather in the air, drawn only for frames with FrameOptions::atmosphere set
// (without it the colour target keeps the flat clear colour of scene_look.hpp):
//   "sky": in the colour pass, one full-screen triangle at depth 0 with depth test EQUAL, so it
//          shades exactly the pixels no geometry covered (shaders/sky.frag);
//   "precipitation": in the transparent pass, camera-relative rain streaks or snowflakes,
//          blended over the image, depth-tested against the city (shaders/precipitation.*).
#include <memory>

#include "engine/render_module.hpp"

namespace polis {

std::unique_ptr<RenderModule> createSkyModule(GpuContext& gpu);
std::unique_ptr<RenderModule> createPrecipitationModule(GpuContext& gpu);

}  // namespace polis
