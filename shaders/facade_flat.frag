#version 450
// Flat-shaded walls: the wall colour under daylight, no grammar. The comparison mode for the
// facade benchmark (--flat-facades) and the look when no grammar library is loaded.
#extension GL_GOOGLE_include_directive : require

#include "shared/frame_counters.glsl"
#include "shared/lighting.glsl"
#include "shared/facade_inputs.glsl"

layout(early_fragment_tests) in;

layout(location = 0) out vec4 out_colour;

void main() {
  countShadedFragment();
  countFacadeEvaluation();  // one wall pixel
  out_colour = vec4(tonemap(shadeDaylight(io_colour.rgb, io_normal, io_world_position)), 1.0);
}
