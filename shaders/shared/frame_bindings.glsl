// The frame set every render module's pipeline layout starts with (see frame_data.h).
#ifndef POLIS_FRAME_BINDINGS_GLSL
#define POLIS_FRAME_BINDINGS_GLSL

#include "frame_data.h"

layout(set = kFrameSet, binding = kFrameUniformsBinding, std140) uniform FrameBlock {
  FrameUniforms frame;
};

#endif
