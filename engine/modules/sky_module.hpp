#pragma once
// The sky, drawn only for frames with FrameOptions::atmosphere set (without it the colour
// target keeps the flat clear colour of scene_look.hpp): in the colour pass, one full-screen
// triangle at depth 0 with depth test EQUAL, so it shades exactly the pixels no geometry
// covered (shaders/sky.frag).
#include <memory>

#include "engine/render_module.hpp"

namespace polis {

std::unique_ptr<RenderModule> createSkyModule(GpuContext& gpu);

}  // namespace polis
