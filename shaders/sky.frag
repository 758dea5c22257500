#version 450
// The sky behind the city: Preetham's clear sky faded through twilight into a moonlit or
// city-glow night, the sun's and the moon's discs (the moon lit from the sun's side), a cloud
// layer by cover, and the horizon haze, so distant geometry (which fades to the same haze
// colour) meets the sky without a seam. environment/atmosphere.cpp's clearSkyExposed mirrors
// the clear part.
#extension GL_GOOGLE_include_directive : require

#include "shared/frame_bindings.glsl"
#include "shared/sky_data.h"
#include "shared/tonemap.glsl"

layout(set = kSkySet, binding = kSkyUniformsBinding, std140) uniform SkyBlock { SkyUniforms sky; };

layout(location = 0) in vec3 in_ray;
layout(location = 0) out vec4 out_colour;

const float kCloudHeightM = 1500.0;
const vec2 kWindMPerS = vec2(6.0, 2.0);

vec3 perez(float cos_theta, float gamma, float cos_gamma) {
  vec3 a = sky.perez[0].xyz, b = sky.perez[1].xyz, c = sky.perez[2].xyz, d = sky.perez[3].xyz,
       e = sky.perez[4].xyz;
  return (1.0 + a * exp(b / max(cos_theta, 0.01))) *
         (1.0 + c * exp(d * gamma) + e * cos_gamma * cos_gamma);
}

vec3 xyYToRgb(vec3 Yxy) {
  float Y = Yxy.x, x = Yxy.y, y = max(Yxy.z, 1e-6);
  vec3 XYZ = vec3(x / y * Y, Y, (1.0 - x - y) / y * Y);
  return max(mat3(3.2406, -0.9689, 0.0557, -1.5372, 1.8758, -0.2040, -0.4986, 0.0415, 1.0570) * XYZ,
             vec3(0.0));
}

vec3 clearSky(vec3 d) {
  vec3 v = d;
  if (v.z < 0.001) v = vec3(normalize(v.xy + vec2(1e-6)) * sqrt(1.0 - 1e-6), 0.001);
  float cos_gamma = clamp(dot(v, sky.model_sun.xyz), -1.0, 1.0);
  vec3 Yxy = sky.zenith_over_f0.xyz * perez(v.z, acos(cos_gamma), cos_gamma);
  float up = max(d.z, 0.0);
  vec3 night = sky.night_sky.rgb * (0.6 + 0.9 * (1.0 - up));
  // Twilight's blue is ozone absorbing the long, low light path's orange (Chappuis band); it
  // shows overhead, while the glow along the horizon keeps its warmth.
  vec3 tint = mix(vec3(1.0), sky.twilight_tint.rgb, sqrt(up));
  return xyYToRgb(Yxy) * sky.zenith_over_f0.w * tint + night;
}

float hash(vec2 p) {
  p = fract(p * vec2(123.34, 456.21));
  p += dot(p, p + 45.32);
  return fract(p.x * p.y);
}

float valueNoise(vec2 p) {
  vec2 i = floor(p), f = fract(p);
  vec2 u = f * f * (3.0 - 2.0 * f);
  return mix(mix(hash(i), hash(i + vec2(1, 0)), u.x), mix(hash(i + vec2(0, 1)), hash(i + vec2(1, 1)), u.x),
             u.y);
}

float fbm(vec2 p) {
  float sum = 0.0, amplitude = 0.5;
  for (int i = 0; i < 5; ++i) {
    sum += amplitude * valueNoise(p);
    p = mat2(1.6, 1.2, -1.2, 1.6) * p;
    amplitude *= 0.5;
  }
  return sum / 0.96875;
}

// Below the horizon the sky pass sees past the ground quad's far edge: the ground goes on there,
// lit like ground.frag's and hazed by distance, so it meets the quad without a seam and reaches
// the haze colour only at the horizon itself, where the sky above starts from it.
vec3 groundBeyond(vec3 d) {
  float height_m = max(frame.camera_position.z - sky.ground.w, 0.1);
  float distance_m = height_m / max(-d.z, 1e-6);
  vec3 albedo = sky.ground.rgb * mix(1.0, 0.6, sky.precipitation.w);  // wet_surface.glsl
  albedo = mix(albedo, vec3(0.82, 0.84, 0.88), frame.weather.y);    // snow_cover.glsl
  vec3 lit = albedo * (frame.sun_colour.rgb * max(frame.sun_direction.z, 0.0) + frame.sky_colour.rgb);
  return mix(lit, frame.haze_colour.rgb, 1.0 - exp(-distance_m * frame.haze_colour.w));
}

void main() {
  vec3 d = normalize(in_ray);
  if (d.z < 0.0) {
    out_colour = vec4(tonemap(groundBeyond(d)), 1.0);
    return;
  }
  vec3 colour = clearSky(d);

  // Discs: the sun limb-darkened, the moon lit by the sun (its phase) on a sphere.
  float disc_cos = sky.model_sun.w;
  float disc_sin = sqrt(1.0 - disc_cos * disc_cos);
  float sun_cos = dot(d, sky.sun.xyz);
  if (sun_cos > disc_cos) {
    float r = sqrt(max(1.0 - sun_cos * sun_cos, 0.0)) / disc_sin;
    colour += sky.sun_disc.rgb * (0.6 + 0.4 * sqrt(max(1.0 - r * r, 0.0)));
  }
  float moon_cos = dot(d, sky.moon.xyz);
  if (moon_cos > disc_cos && sky.moon.z > -0.02) {
    vec3 offset = (d - sky.moon.xyz * moon_cos) / disc_sin;  // disc plane, radius 1
    vec3 normal = offset - sky.moon.xyz * sqrt(max(1.0 - dot(offset, offset), 0.0));
    float lit = clamp(dot(normal, sky.sun.xyz) * 4.0, 0.0, 1.0);
    colour = mix(colour, sky.moon_disc.rgb * lit + colour * 0.6, 0.95);
  }

  // Clouds: one layer at kCloudHeightM, its cover the share of the sky under cloud.
  float cover = sky.cloud_lit.w;
  if (cover > 0.0 && d.z > 0.0) {
    vec2 p = frame.camera_position.xy + d.xy / max(d.z, 0.02) * kCloudHeightM +
             kWindMPerS * sky.cloud_dark.w;
    float n = fbm(p / 2200.0);
    // Fog hides the cloud layer above it.
    float density = smoothstep(1.0 - cover - 0.12, 1.0 - cover + 0.28, n) * smoothstep(0.0, 0.06, d.z) *
                    (1.0 - 0.85 * sky.night_sky.w);
    float thickness = clamp(cover * 0.7 + (n - 0.5) * 0.8, 0.0, 1.0);
    vec3 cloud = mix(sky.cloud_lit.rgb, sky.cloud_dark.rgb, thickness);
    // Thin edges towards the sun glow (forward scattering).
    cloud += sky.cloud_lit.rgb * 0.6 * pow(max(sun_cos, 0.0), 12.0) * (1.0 - thickness);
    colour = mix(colour, cloud, density);
  }

  // Haze: the horizon ahead is the haze colour; fog climbs higher into the sky.
  float fog = sky.night_sky.w;
  float scale = mix(0.03, 0.5, fog);
  float haze = exp(-max(d.z, 0.0) / scale);
  colour = mix(colour, sky.haze.rgb, clamp(haze, 0.0, 1.0));
  out_colour = vec4(tonemap(colour), 1.0);
}
