#pragma once
// environment/'s atmosphere into the frame: pre-exposed light, ambient and haze into
// FrameUniforms (so no module shader changes), the sky pass's and weather pass's uniforms.
#include "engine/renderer.hpp"
#include "environment/atmosphere.hpp"
#include "shaders/shared/frame_data.h"
#include "shaders/shared/sky_data.h"

namespace polis {

// The look for this camera (its forward direction picks the haze colour).
AtmosphereLook frameAtmosphere(const Camera& camera, const AtmosphereState& state);

// Replaces sun_direction, sun_colour, sky_colour, ground_colour and haze_colour, and sets
// weather (wetness, rain, snow, exposure).
void applyAtmosphere(gpu::FrameUniforms& uniforms, const AtmosphereLook& look);

// inverse_view_proj from `view_proj` (the frame's), the rest from the look.
gpu::SkyUniforms makeSkyUniforms(const AtmosphereLook& look, const glm::mat4& view_proj);

}  // namespace polis
