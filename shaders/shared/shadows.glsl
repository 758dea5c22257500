// Cascaded sun shadow maps (engine/shadow_maps, engine/shadow_cascades): the share of direct
// sun reaching a surface point, for every module's sun term (lighting.glsl). Needs the frame
// set (frame_bindings.glsl) included first.
#ifndef POLIS_SHADOWS_GLSL
#define POLIS_SHADOWS_GLSL

#include "shadow_data.h"

layout(set = kFrameSet, binding = kShadowUniformsBinding, std140) uniform ShadowBlock {
  ShadowUniforms shadow;
};
// Compare sampler, GREATER_OR_EQUAL under reversed depth: 1 where the point is at least as near
// the sun as the nearest caster; bilinear, so each tap is already a 2x2 filter. The border
// is depth 0 (nothing cast), so the box's outside is lit.
layout(set = kFrameSet, binding = kShadowMapBinding) uniform sampler2DArrayShadow shadow_map;

// Bias in world units, scaled by the cascade's texel so it holds across cascades: the point
// moves off the surface along its normal as far as the filter reaches at grazing sun (normal
// offset), and towards the sun by a slope-scaled amount (the depth a texel spans on a slope).
const float kShadowNormalOffsetTexels = 1.0;
const float kShadowDepthBiasTexels = 0.6;
const float kShadowSlopeBiasTexels = 0.6;

float sampleShadowCascade(uint c, vec3 p, vec3 n, vec3 l) {
  float texel = shadow.texel_m[c];
  float radius = shadow.params.z;
  float n_dot_l = clamp(dot(n, l), 0.0, 1.0);
  float sin_l = sqrt(1.0 - n_dot_l * n_dot_l);
  float tan_l = min(sin_l / max(n_dot_l, 0.05), 8.0);
  vec3 q = p + n * (texel * kShadowNormalOffsetTexels * (1.0 + radius) * sin_l) +
           l * (texel * (kShadowDepthBiasTexels + kShadowSlopeBiasTexels * radius * tan_l));
  vec4 clip = shadow.cascade_view_proj[c] * vec4(q, 1.0);
  vec2 uv = clip.xy * 0.5 + 0.5;
  float ref = clamp(clip.z, 0.0, 1.0);
  vec2 step_uv = vec2(radius * shadow.params.w);
  float lit = 0.0;
  for (int y = -1; y <= 1; ++y)
    for (int x = -1; x <= 1; ++x)
      lit += texture(shadow_map, vec4(uv + vec2(x, y) * step_uv, float(c), ref));
  return lit * (1.0 / 9.0);
}

// 1 fully lit .. 0 fully shadowed. Cascade by view distance, blended into the next over the
// last share of each; the last fades out to lit at the end of the shadowed range.
float sunShadow(vec3 p, vec3 n) {
  uint count = uint(shadow.params.x);
  if (count == 0u) return 1.0;
  float depth = -(frame.view * vec4(p, 1.0)).z;
  if (depth >= shadow.split_far[count - 1u]) return 1.0;
  uint c = 0u;
  while (c + 1u < count && depth > shadow.split_far[c]) ++c;
  vec3 l = frame.sun_direction.xyz;
  vec3 nn = normalize(n);
  float lit = sampleShadowCascade(c, p, nn, l);
  float far_m = shadow.split_far[c];
  float band = (far_m - shadow.split_near[c]) * shadow.params.y;
  float t = clamp((depth - (far_m - band)) / max(band, 1e-3), 0.0, 1.0);
  if (t > 0.0) {
    float next = c + 1u < count ? sampleShadowCascade(c + 1u, p, nn, l) : 1.0;
    lit = mix(lit, next, t);
  }
  return lit;
}

#endif
