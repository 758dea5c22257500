// Counting shaded fragments in the shader itself. Pipeline statistics cannot show what the
// prepass saves on every device: lavapipe counts rasterised fragments before the depth test
// (even in a pass without a fragment shader). Fragment shaders of colour pipelines call
// countShadedFragment() once; with early_fragment_tests, fragments that fail the depth test
// never run, and helper invocations' atomics have no effect, so the count is exact.
#ifndef POLIS_FRAME_COUNTERS_GLSL
#define POLIS_FRAME_COUNTERS_GLSL

#include "frame_bindings.glsl"

layout(set = kFrameSet, binding = kFrameCountersBinding, std430) buffer FrameCountersBlock {
  FrameCounters counters;
};

void countShadedFragment() {
  // One atomic per fragment on one address: fine for tests and comparisons, not for timing,
  // so it only runs when the frame asks for statistics.
  if ((frame.flags.x & kFrameFlagCountFragments) != 0u) atomicAdd(counters.shaded_fragments, 1u);
}

void countFacadeEvaluation() {
  if ((frame.flags.x & kFrameFlagCountFragments) != 0u) atomicAdd(counters.facade_evaluations, 1u);
}

// The proxy volumes' work is counted apart: it is the extra shading conservative detail costs.
void countProxyFragment() {
  if ((frame.flags.x & kFrameFlagCountFragments) != 0u) atomicAdd(counters.proxy_fragments, 1u);
}

void countProxyEvaluation() {
  if ((frame.flags.x & kFrameFlagCountFragments) != 0u) atomicAdd(counters.proxy_evaluations, 1u);
}

#endif
