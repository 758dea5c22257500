#version 450
// Detail colour after the detail depth pass (EQUAL): frames, glass, stone sills, doors and
// railings, lit like the walls.
#extension GL_GOOGLE_include_directive : require

#include "shared/facade_detail.h"
#include "shared/facade_detail_clip.glsl"
#include "shared/frame_counters.glsl"
#include "shared/lighting.glsl"
#include "shared/window_light.glsl"

layout(early_fragment_tests) in;

layout(location = 0) in vec3 in_world_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) flat in uint in_material;
layout(location = 3) flat in vec3 in_colour;
layout(location = 4) in vec2 in_opening;
layout(location = 5) in float in_out_m;
layout(location = 6) flat in uint in_light;

layout(location = 0) out vec4 out_colour;

vec3 albedoOf(uint material) {
  if (material == kDetailMaterialFrame) return vec3(0.80, 0.79, 0.76);
  if (material == kDetailMaterialStone) return vec3(0.66, 0.63, 0.57);
  if (material == kDetailMaterialWood || material == kDetailMaterialDoor) return vec3(0.24, 0.15, 0.09);
  if (material == kDetailMaterialMetal) return vec3(0.16, 0.16, 0.17);
  if (material == kDetailMaterialSign) return in_colour;  // the shop kind's sign colour
  if (material == kDetailMaterialBrick) return in_colour * vec3(1.0, 0.8, 0.7);
  return in_colour;  // wall, plaster: the reveal lining is the wall
}

void main() {
  if (outsideOpening(in_opening, in_out_m)) discard;
  countShadedFragment();
  vec3 n = normalize(in_normal);
  setSurface(in_material == kDetailMaterialGlass ? 0.05 : in_material == kDetailMaterialMetal ? 0.35 : kDefaultRoughness,
             in_material == kDetailMaterialMetal ? 1.0 : 0.0);
  LitSurface lit = litSurface(albedoOf(in_material), n, in_world_position);
  if (in_material == kDetailMaterialGlass) {
    // The pane mirrors the sky over a dim room (lit windows glow), as the grammar pass's glass.
    vec3 v = normalize(frame.camera_position.xyz - in_world_position);
    vec3 r = reflect(-v, n);
    float fresnel = 0.04 + 0.96 * pow(1.0 - clamp(dot(v, n), 0.0, 1.0), 5.0);
    lit.albedo = vec3(0.05, 0.06, 0.07);
    lit.sun_visibility = 0.3;
    lit.emission = windowEmission(in_light);
    lit.mirror = fresnel * 0.9 + 0.06;
    lit.mirror_radiance = (r.z < 0.0 ? frame.ground_colour.rgb * 0.6
                                     : mix(frame.haze_colour.rgb, frame.sky_colour.rgb * 1.4, sqrt(r.z)));
    lit.wet_scale = 0.0;
  }
  out_colour = vec4(tonemap(shadeSurface(lit)), 1.0);
}
