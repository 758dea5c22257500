// Shading shared by the opaque modules: daylight (Lambert sun + hemisphere ambient + distance
// haze) and the local lights of the clustered Forward+ pass (GGX specular + Lambert diffuse).
// Inputs and output are linear RGB; the sRGB colour target encodes on store.
//
// Radiometric convention: a light's colour (GpuLight::colour_inner.rgb) and the sun colour are
// both the irradiance a surface facing them receives, so a Lambert surface reflects
// albedo * colour * cos. The GGX term is scaled alike (by pi against the textbook BRDF).
#ifndef POLIS_LIGHTING_GLSL
#define POLIS_LIGHTING_GLSL

#include "frame_bindings.glsl"
#include "clusters.glsl"
#include "shadows.glsl"
#include "tonemap.glsl"

const float kPi = 3.14159265;
const float kDefaultRoughness = 0.8;  // weathered plaster, asphalt, roof tiles: mostly matte

// The surface the next shade*() call lights with local lights. Shaders set these before
// shading (setSurface); untouched they give a rough dielectric.
float g_surface_roughness = kDefaultRoughness;
float g_surface_metalness = 0.0;

void setSurface(float roughness, float metalness) {
  g_surface_roughness = clamp(roughness, 0.03, 1.0);
  g_surface_metalness = clamp(metalness, 0.0, 1.0);
}

// Facade surfaces by grammar::Material id (grammar/terminal_info.hpp order: wall, plaster,
// brick, stone, concrete, glass, frame, wood, metal, door, sign, awning, roof; checked by
// tests/unit/engine/light_clusters.cpp).
const float kFacadeRoughness[13] = float[13](0.85, 0.9, 0.85, 0.7, 0.8, 0.05, 0.45, 0.65, 0.35,
                                             0.55, 0.45, 0.8, 0.7);
void setFacadeSurface(uint material) {
  uint m = min(material, 12u);
  setSurface(kFacadeRoughness[m], m == 8u ? 1.0 : 0.0);
}

// Haze fades distant surfaces into the sky colour, which hides the ground's far edge.
float hazeAmount(vec3 world_position) {
  float distance_m = distance(world_position, frame.camera_position.xyz);
  return 1.0 - exp(-distance_m * frame.haze_colour.w);
}
vec3 applyHaze(vec3 lit, vec3 world_position) {
  return mix(lit, frame.haze_colour.rgb, hazeAmount(world_position));
}

// GGX (Trowbridge-Reitz) normal distribution; alpha = roughness^2.
float ggxDistribution(float n_dot_h, float alpha) {
  float a2 = alpha * alpha;
  float d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
  return a2 / (kPi * d * d);
}

// Smith-Schlick visibility with k = (r + 1)^2 / 8 (Karis 2013), divided by 4 n.l n.v.
float smithVisibility(float n_dot_v, float n_dot_l, float roughness) {
  float k = (roughness + 1.0) * (roughness + 1.0) / 8.0;
  float gv = n_dot_v / (n_dot_v * (1.0 - k) + k);
  float gl = n_dot_l / (n_dot_l * (1.0 - k) + k);
  return gv * gl / max(4.0 * n_dot_v * n_dot_l, 1e-4);
}

vec3 fresnelSchlick(vec3 f0, float cos_theta) {
  return f0 + (1.0 - f0) * pow(1.0 - clamp(cos_theta, 0.0, 1.0), 5.0);
}

// Reflected share of irradiance arriving from l (unit, towards the light) seen from v (unit,
// towards the eye): Lambert diffuse + GGX specular, in the convention above.
vec3 brdfDirect(vec3 albedo, vec3 n, vec3 v, vec3 l, float roughness, float metalness) {
  vec3 h = normalize(l + v);
  float n_dot_l = max(dot(n, l), 0.0);
  float n_dot_v = max(dot(n, v), 1e-3);
  float n_dot_h = max(dot(n, h), 0.0);
  vec3 f0 = mix(vec3(0.04), albedo, metalness);
  vec3 f = fresnelSchlick(f0, dot(v, h));
  float alpha = roughness * roughness;
  vec3 specular = f * (ggxDistribution(n_dot_h, alpha) * smithVisibility(n_dot_v, n_dot_l, roughness));
  vec3 diffuse = (1.0 - f) * (1.0 - metalness) * albedo;
  return diffuse + specular * kPi;
}

// Inverse square with a window that reaches 0 smoothly at the range (Karis 2013); distances
// under 10 cm are clamped so a light touching a surface stays finite.
float lightFalloff(float distance2, float range) {
  float ratio2 = distance2 / (range * range);
  float window = clamp(1.0 - ratio2 * ratio2, 0.0, 1.0);
  return window * window / max(distance2, 0.01);
}

vec3 shadeLocalLight(GpuLight light, vec3 albedo, vec3 n, vec3 v, vec3 p, float roughness,
                     float metalness) {
  vec3 to_light = light.position_range.xyz - p;
  float d2 = dot(to_light, to_light);
  float range = light.position_range.w;
  if (d2 >= range * range) return vec3(0.0);
  vec3 l = to_light * inversesqrt(max(d2, 1e-8));
  float n_dot_l = dot(n, l);
  if (n_dot_l <= 0.0) return vec3(0.0);
  float attenuation = lightFalloff(d2, range);
  float cos_outer = light.direction_outer.w;
  if (cos_outer > -1.0) {
    float cos_angle = dot(-l, light.direction_outer.xyz);
    attenuation *= smoothstep(cos_outer, max(light.colour_inner.w, cos_outer + 1e-4), cos_angle);
  }
  if (attenuation <= 0.0) return vec3(0.0);
  return brdfDirect(albedo, n, v, l, roughness, metalness) * light.colour_inner.rgb *
         (attenuation * n_dot_l);
}

// Cluster of this fragment (fragment shaders only): its tile, and its slice by the distance
// the reversed-Z depth encodes (depth = near / distance).
uint fragmentCluster() {
  uvec2 tile = min(uvec2(gl_FragCoord.xy * frame.viewport.zw * vec2(frame.clusters.xy)),
                   frame.clusters.xy - 1u);
  float d = clusterNear() / max(gl_FragCoord.z, 1e-9);
  return clusterIndex(uvec3(tile, sliceOfDepth(d)));
}

// Every local light reaching point p: the fragment's cluster list, or all lights in the brute
// force comparison mode. Zero with lights off or none on (daylight stays unchanged).
vec3 localLights(vec3 albedo, vec3 normal, vec3 p) {
  uint mode = frame.lights.y;
  uint count = frame.lights.x;
  if (mode == kLightModeOff || count == 0u) return vec3(0.0);
  vec3 n = normalize(normal);
  vec3 v = normalize(frame.camera_position.xyz - p);
  float roughness = g_surface_roughness, metalness = g_surface_metalness;
  vec3 sum = vec3(0.0);
  if (mode == kLightModeBrute) {
    for (uint i = 0u; i < count; ++i)
      sum += shadeLocalLight(lights[i], albedo, n, v, p, roughness, metalness);
    return sum;
  }
  uint cluster = fragmentCluster();
  uint capacity = frame.clusters.w;
  uint listed = min(cluster_counts[cluster], capacity);
  for (uint i = 0u; i < listed; ++i)
    sum += shadeLocalLight(lights[cluster_indices[cluster * capacity + i]], albedo, n, v, p,
                           roughness, metalness);
  return sum;
}

// Local lights on a surface whose colour was already hazed (glass): what reaches the eye.
vec3 localLightsHazed(vec3 albedo, vec3 normal, vec3 p) {
  return localLights(albedo, normal, p) * (1.0 - hazeAmount(p));
}

// sun_visibility: share of direct sun reaching the point (1 unshadowed, 0 in shadow);
// ambient_occlusion: share of the sky and ground light reaching it.
vec3 litDaylight(vec3 albedo, vec3 normal, float sun_visibility, float ambient_occlusion) {
  vec3 n = normalize(normal);
  float lambert = max(dot(n, frame.sun_direction.xyz), 0.0) * sun_visibility;
  // Hemisphere ambient: sky light from above, warm bounce from the ground below.
  vec3 ambient = mix(frame.ground_colour.rgb, frame.sky_colour.rgb, n.z * 0.5 + 0.5) *
                 ambient_occlusion;
  return albedo * (frame.sun_colour.rgb * lambert + ambient);
}

#include "wet_surface.glsl"
#include "snow_cover.glsl"

// A surface point as the one shading call of a shader sees it. sun_visibility: what the
// caller knows shadows the sun (a window's recess; the cascaded shadow maps are applied in
// shadeSurface, so every module's sun term is shadowed alike); ambient_occlusion: the share of
// sky and ground light reaching it; emission: its own light (a lit window); mirror: the share
// of `mirror_radiance` it reflects instead of its diffuse light (glass: Fresnel), local lights'
// highlights stay on top; wet_scale: 1 for porous surfaces, 0 for those rain leaves as they are.
struct LitSurface {
  vec3 albedo;
  vec3 normal;
  vec3 position;
  float sun_visibility;
  float ambient_occlusion;
  vec3 emission;
  float mirror;
  vec3 mirror_radiance;
  float wet_scale;
};

LitSurface litSurface(vec3 albedo, vec3 normal, vec3 world_position) {
  LitSurface s;
  s.albedo = albedo;
  s.normal = normal;
  s.position = world_position;
  s.sun_visibility = 1.0;
  s.ambient_occlusion = 1.0;
  s.emission = vec3(0.0);
  s.mirror = 0.0;
  s.mirror_radiance = vec3(0.0);
  s.wet_scale = 1.0;
  return s;
}

// The one place a surface's light is summed: sun with shadows, sky and ground, snow and rain
// on it, local lights, haze. A shader calls it once per pixel: CPU devices run every branch of
// a shader for every pixel under a mask, so a call per branch would pay for the shadow taps
// and the light loop once per branch.
vec3 shadeSurface(LitSurface s) {
  vec3 n = normalize(s.normal);
  vec3 albedo = s.albedo;
  if (frame.weather.y > 0.0) albedo = snowCovered(albedo, n, s.position, frame.weather.y);
  float sun = s.sun_visibility;
  if (sun > 0.0 && dot(s.normal, frame.sun_direction.xyz) > 0.0) sun *= sunShadow(s.position, s.normal);
  float wetness = min(frame.weather.x, 1.0) * s.wet_scale;
  WetFilm film = wetFilm(albedo, n, s.position, wetness);
  vec3 local = localLights(film.albedo, n, s.position);
  vec3 lit = litDaylight(film.albedo, n, sun, s.ambient_occlusion) + s.emission + local;
  if (wetness > 0.0)
    lit = wetReflections(lit, n, s.position, sun, s.ambient_occlusion, wetness, film.puddle);
  // mix(a + local, b, m) + local * m: the mirror replaces the diffuse light, not the lamps'
  // highlights on it.
  lit = mix(lit, s.mirror_radiance * s.ambient_occlusion, s.mirror) + local * s.mirror;
  return applyHaze(lit, s.position);
}

vec3 shadeDaylightOccluded(vec3 albedo, vec3 normal, vec3 world_position, float sun_visibility,
                           float ambient_occlusion) {
  LitSurface s = litSurface(albedo, normal, world_position);
  s.sun_visibility = sun_visibility;
  s.ambient_occlusion = ambient_occlusion;
  return shadeSurface(s);
}

vec3 shadeDaylight(vec3 albedo, vec3 normal, vec3 world_position) {
  return shadeSurface(litSurface(albedo, normal, world_position));
}

#endif
