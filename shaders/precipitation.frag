#version 450
// Rain streaks lit by the sky and the sun (pre-exposed frame light), blended over the image.
#extension GL_GOOGLE_include_directive : require

#include "shared/frame_bindings.glsl"
#include "shared/sky_data.h"
#include "shared/tonemap.glsl"

layout(set = kSkySet, binding = kSkyUniformsBinding, std140) uniform SkyBlock { SkyUniforms sky; };

layout(location = 0) in vec2 in_streak;
layout(location = 1) in float in_fade;
layout(location = 0) out vec4 out_colour;

void main() {
  bool snow = sky.precipitation.y > sky.precipitation.x;
  // Drops refract the bright sky above them; flakes scatter everything, so they are whiter.
  vec3 light = frame.sky_colour.rgb * (snow ? 2.2 : 1.6) + frame.sun_colour.rgb * 0.3 + vec3(0.02);
  float across = 1.0 - abs(in_streak.x);
  float along = snow ? 1.0 : sin(3.14159 * in_streak.y);
  float alpha = (snow ? 0.85 : 0.45) * across * along * in_fade;
  out_colour = vec4(tonemap(light), alpha);
}
