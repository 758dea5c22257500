// Wet surfaces after rain (frame.weather.x, environment/weather.hpp): included by lighting.glsl
// after litDaylight and localLights; shadeSurface applies the film only while the wetness is
// above 0, so dry frames light exactly as without it. After Lagarde's "Water drop" notes: a water
// film darkens porous albedo (light is trapped by total internal reflection in the wet pores),
// makes the surface smoother (sharper, stronger highlights), and on flat ground collects in
// puddles that are a mirror of the sky.
#ifndef POLIS_WET_SURFACE_GLSL
#define POLIS_WET_SURFACE_GLSL

const float kWetAlbedoScale = 0.6;     // soaked plaster, asphalt, stone: ~40 % darker
const float kPuddleAlbedoScale = 0.3;  // under standing water almost only the reflection shows
const float kWetRoughnessScale = 0.45;
const float kPuddleRoughness = 0.06;
const float kWaterF0 = 0.02;           // water's normal-incidence reflectance (n = 1.33)
const float kPuddleCellM = 2.5;        // puddle size: a few metres across

float wetHash(vec2 p) {
  p = fract(p * vec2(234.34, 435.35));
  p += dot(p, p + 34.23);
  return fract(p.x * p.y);
}

float wetNoise(vec2 p) {
  vec2 i = floor(p), f = fract(p);
  vec2 u = f * f * (3.0 - 2.0 * f);
  return mix(mix(wetHash(i), wetHash(i + vec2(1, 0)), u.x),
             mix(wetHash(i + vec2(0, 1)), wetHash(i + vec2(1, 1)), u.x), u.y);
}

// 0..1: how much standing water lies at p on a surface with unit normal n. Only near-horizontal
// surfaces hold water; more of them the wetter it is.
float puddleAmount(vec3 p, vec3 n, float wetness) {
  float flat_ground = smoothstep(0.96, 0.995, n.z);
  if (flat_ground <= 0.0) return 0.0;
  vec2 q = p.xy / kPuddleCellM;
  float noise = 0.65 * wetNoise(q) + 0.35 * wetNoise(q * 2.7 + 17.0);
  float threshold = mix(0.9, 0.66, wetness);
  float sharp = smoothstep(threshold, threshold + 0.05, noise);
  // Where a puddle cell shrinks below a few pixels the pattern would only alias: its share of
  // the ground (about (1 - threshold) x 0.6 for this noise) stands in for it.
  float cells_per_pixel = max(fwidth(q.x), fwidth(q.y));
  float mean = (1.0 - threshold) * 0.6;
  float amount = mix(sharp, mean, smoothstep(0.15, 0.5, cells_per_pixel));
  return flat_ground * amount * smoothstep(0.3, 0.8, wetness);
}

// The sky's radiance seen in direction r (unit, world): the haze at the horizon to the exposed
// sky light above, as the facade glass reflects it.
vec3 wetSkyRadiance(vec3 r) {
  return mix(frame.haze_colour.rgb, frame.sky_colour.rgb * 1.4, sqrt(clamp(r.z, 0.0, 1.0)));
}

// The water film on a surface: its albedo under the film, and the puddle share. Sets the
// surface's roughness for the lights that follow (smoother when wet). Wetness 0 leaves both.
struct WetFilm {
  vec3 albedo;
  float puddle;
};
WetFilm wetFilm(vec3 albedo, vec3 n, vec3 p, float wetness) {
  WetFilm film;
  film.albedo = albedo;
  film.puddle = 0.0;
  if (wetness <= 0.0) return film;
  film.puddle = puddleAmount(p, n, wetness);
  film.albedo = albedo * mix(1.0, kWetAlbedoScale, wetness);
  film.albedo *= mix(1.0, kPuddleAlbedoScale / kWetAlbedoScale, film.puddle);
  float roughness = mix(g_surface_roughness * mix(1.0, kWetRoughnessScale, wetness), kPuddleRoughness,
                        film.puddle);
  g_surface_roughness = max(roughness, 0.03);
  return film;
}

// What the film adds to the light `lit` of the wet surface: the sun's highlight on the water
// (the dry model has none: matte surfaces) and the sky it mirrors, faint and blurred on wet
// walls, sharp in puddles.
vec3 wetReflections(vec3 lit, vec3 n, vec3 p, float sun_visibility, float ambient_occlusion,
                    float wetness, float puddle) {
  vec3 v = normalize(frame.camera_position.xyz - p);
  vec3 l = frame.sun_direction.xyz;
  float n_dot_l = max(dot(n, l), 0.0);
  if (n_dot_l > 0.0) {
    vec3 h = normalize(l + v);
    float n_dot_v = max(dot(n, v), 1e-3);
    vec3 f = fresnelSchlick(vec3(kWaterF0), dot(v, h));
    float specular = ggxDistribution(max(dot(n, h), 0.0), g_surface_roughness * g_surface_roughness) *
                     smithVisibility(n_dot_v, n_dot_l, g_surface_roughness);
    lit += f * specular * kPi * frame.sun_colour.rgb * n_dot_l * sun_visibility * wetness;
  }
  vec3 r = reflect(-v, n);
  float fresnel = fresnelSchlick(vec3(kWaterF0), max(dot(n, v), 0.0)).x;
  float mirror = mix(0.35 * wetness * (1.0 - g_surface_roughness), 1.0, puddle);
  return mix(lit, wetSkyRadiance(r) * ambient_occlusion, clamp(fresnel * mirror, 0.0, 1.0));
}

#endif
