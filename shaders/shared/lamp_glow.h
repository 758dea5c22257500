// The visible glow of lamp heads at night: one camera-facing sprite per lit lamp head, drawn
// in the transparent pass (engine/modules/lamp_glow_module). Shared by C++ and GLSL.
#ifndef POLIS_SHARED_LAMP_GLOW_H
#define POLIS_SHARED_LAMP_GLOW_H

#include "types.h"

POLIS_GPU_BEGIN

POLIS_CONSTANT(uint, kLampGlowBinding, 0)  // vertex buffer binding, per instance
POLIS_CONSTANT(uint, kLampGlowPositionLocation, 0)
POLIS_CONSTANT(uint, kLampGlowColourLocation, 1)

struct LampGlow {
  vec4 position_radius;  // xyz the light's position (world metres), w the glowing part's radius
  vec4 colour;           // rgb the light's colour (brightest channel 1), w unused
};

POLIS_GPU_END

#endif
