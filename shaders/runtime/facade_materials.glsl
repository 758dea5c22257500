// Facade terminals' look: recess geometry by ray-box intersection in the cell, procedural
// material patterns in facade metres, glass reflecting the sky. Needs the composer's constants
// (kMaterial*, kTerminalFlag*, kShopSignColour) and the generated terminal table.
#ifndef POLIS_FACADE_MATERIALS_GLSL
#define POLIS_FACADE_MATERIALS_GLSL

#include "shared/lighting.glsl"
#include "shared/window_light.glsl"
#include "runtime/facade_textures.glsl"

struct SurfacePoint {
  vec2 uv;          // facade metres of the point the eye sees (moved into the recess)
  vec3 normal_f;    // its face's normal in facade space (x along u, y up, z out of the wall)
  float sun;        // direct sun reaching it: the recess edge casts shadows
  float ao;         // ambient light reaching it: recesses see less sky
  bool reveal;      // on a side face of the recess: shaded as the wall, not the terminal
  bool back_plane;  // on the recess's back plane, inside the same cell
};

bool insideCell(vec2 uv, vec2 lo, vec2 hi) {
  return all(greaterThanEqual(uv, lo)) && all(lessThanEqual(uv, hi));
}

// Sun visibility of a point `depth` metres behind the wall plane inside a recessed cell: the
// sun ray must leave through the cell's opening.
float recessSun(vec2 uv, float depth, vec2 lo, vec2 hi, vec3 sun_f) {
  if (sun_f.z <= 1e-4) return 0.0;
  return insideCell(uv + sun_f.xy / sun_f.z * depth, lo, hi) ? 1.0 : 0.0;
}

SurfacePoint facadeSurface(FacadeHit hit, vec2 uv, vec3 eye_f, vec3 sun_f) {
  SurfacePoint s;
  s.uv = uv;
  s.normal_f = vec3(0.0, 0.0, 1.0);
  s.sun = 1.0;
  s.ao = 1.0;
  s.reveal = false;
  s.back_plane = false;
  float depth = hit.depth;
  // Flush or protruding terminals stay flat here; detail meshes give those their relief.
  if (depth <= 1e-3 || eye_f.z <= 1e-4) return s;
  vec2 lo = hit.cell_min, hi = hit.cell_min + hit.cell_size;
  // Going into the wall, the view ray moves by `slope` metres per metre of depth.
  vec2 slope = -eye_f.xy / eye_f.z;
  vec2 back = uv + slope * depth;
  if (insideCell(back, lo, hi)) {
    s.uv = back;
    s.back_plane = true;
    s.sun = recessSun(back, depth, lo, hi, sun_f);
    s.ao = 0.7;
    return s;
  }
  // The ray meets a reveal first: the cell edge it crosses at the smallest depth.
  float dx = slope.x > 0.0 ? (hi.x - uv.x) / slope.x : slope.x < 0.0 ? (lo.x - uv.x) / slope.x : 1e9;
  float dy = slope.y > 0.0 ? (hi.y - uv.y) / slope.y : slope.y < 0.0 ? (lo.y - uv.y) / slope.y : 1e9;
  float d = clamp(min(dx, dy), 0.0, depth);
  s.uv = uv + slope * d;
  s.normal_f = dx < dy ? vec3(slope.x > 0.0 ? -1.0 : 1.0, 0.0, 0.0)
                       : vec3(0.0, slope.y > 0.0 ? -1.0 : 1.0, 0.0);
  s.sun = recessSun(s.uv, d, lo, hi, sun_f);
  s.ao = mix(1.0, 0.65, d / depth);
  s.reveal = true;
  return s;
}

// Metres of wall one pixel covers, set in main() where derivatives are defined: patterns finer
// than a pixel fade to their average instead of shimmering.
float g_footprint_m = 0.0;

float patternDetail(float feature_m) {
  return 1.0 - smoothstep(0.5 * feature_m, 2.0 * feature_m, g_footprint_m);
}

float hash12(vec2 p) {
  vec3 p3 = fract(vec3(p.xyx) * 0.1031);
  p3 += dot(p3, p3.yzx + 33.33);
  return fract((p3.x + p3.y) * p3.z);
}

// 0 on mortar, 1 on the unit; units of `size` metres, every other course shifted by half.
float bondMask(vec2 uv, vec2 size, float joint, out vec2 unit) {
  float course = floor(uv.y / size.y);
  vec2 p = vec2(uv.x / size.x + 0.5 * mod(course, 2.0), uv.y / size.y);
  unit = floor(p);
  vec2 f = fract(p) * size;
  vec2 edge = min(f, size - f);
  return step(joint * 0.5, min(edge.x, edge.y));
}

vec3 materialAlbedo(uint material, vec3 colour, vec2 uv) {
  vec2 unit;
  if (material == kMaterialBrick) {
    float m = bondMask(uv, vec2(0.25, 0.0833), 0.012, unit);
    float v = 0.85 + 0.3 * hash12(unit);
    vec3 average = mix(vec3(0.55, 0.53, 0.5), colour, 0.85);
    return mix(average, mix(vec3(0.55, 0.53, 0.5), colour * v, m), patternDetail(0.08));
  }
  if (material == kMaterialStone) {
    float m = bondMask(uv, vec2(0.62, 0.34), 0.015, unit);
    float v = 0.9 + 0.18 * hash12(unit + 7.0);
    return mix(colour * 0.97, mix(colour * 0.8, colour * v, m), patternDetail(0.3));
  }
  if (material == kMaterialConcrete) {
    float panel = step(0.02, min(fract(uv.x / 2.4) * 2.4, fract(uv.y / 1.2) * 1.2));
    return colour * mix(0.75, 0.95 + 0.05 * hash12(floor(uv * 8.0)), panel);
  }
  if (material == kMaterialWood || material == kMaterialDoor) {
    float plank = step(0.008, fract(uv.x / 0.12) * 0.12);
    float detail = patternDetail(0.12);
    return colour * mix(0.92, mix(0.6, 0.9 + 0.15 * hash12(vec2(floor(uv.x / 0.12), 3.0)), plank), detail);
  }
  if (material == kMaterialMetal) {
    float rib = 0.85 + 0.15 * step(0.5, fract(uv.x / 0.2));
    return colour * rib;
  }
  // Plaster and walls: faint large-scale variation keeps big walls from looking like paper.
  return colour * (0.94 + 0.06 * hash12(floor(uv * 1.5)));
}

// What the building's own wall is made of (building:material), when the terminal is the wall.
uint wallMaterial(uint material, uint building_material) {
  if (material != kMaterialWall) return material;
  if (building_material == kWallMaterialBrick) return kMaterialBrick;
  if (building_material == kWallMaterialStone) return kMaterialStone;
  if (building_material == kWallMaterialConcrete) return kMaterialConcrete;
  if (building_material == kWallMaterialWood) return kMaterialWood;
  if (building_material == kWallMaterialMetal) return kMaterialMetal;
  if (building_material == kWallMaterialGlass) return kMaterialGlass;
  return kMaterialPlaster;
}

vec3 skyRadiance(vec3 direction) {
  // Below the horizon the reflection sees the street and the houses opposite: dark and warm.
  if (direction.z < 0.0) return frame.ground_colour.rgb * 0.6;
  return mix(frame.haze_colour.rgb, frame.sky_colour.rgb * 1.4, sqrt(direction.z));
}

// The light code of the window `terminal` shows in this cell (0 when not a window or dark).
uint cellLight(uint terminal, uint cell_key) {
  if (kTerminalMaterial[terminal] != kMaterialGlass) return 0u;
  bool shop_front = fgWall_shop_kind(io_ids) != 0u && (kTerminalFlags[terminal] & kTerminalFlagLit) == 0u;
  if ((kTerminalFlags[terminal] & kTerminalFlagLit) == 0u && !shop_front) return 0u;
  uint h = cell_key * 2654435761u ^ io_ids.y * 2246822519u ^ floatBitsToUint(io_start.x);
  h = (h ^ (h >> 15)) * 2246822519u;
  h ^= h >> 13;
  return windowLightCode(float(h & 0xFFFFFFu) / 16777216.0, shop_front);
}

vec3 terminalColour(uint terminal) {
  uint flags = kTerminalFlags[terminal];
  if ((flags & kTerminalFlagColourWall) != 0u) return io_colour.rgb;
  if ((flags & kTerminalFlagColourShop) != 0u) {
    uint shop = min(fgWall_shop_kind(io_ids), kShopKindCount - 1u);
    return kShopSignColour[shop];
  }
  return kTerminalColour[terminal];
}

// Shop sign: its colour, the shop kind's icon at the left end and a row of light "letters"
// after it, different per building.
vec3 signAlbedo(vec3 colour, vec2 local, vec2 size) {
  float icon = signIcon(local, size);
  float text_start = size.x >= size.y * 2.0 ? (kSignIconPadM * 2.0 + size.y) / size.x : 0.12;
  float row = step(0.3, local.y) * step(local.y, 0.7);
  float glyph = step(0.35, hash12(vec2(floor(local.x * 14.0), float(io_ids.y & 1023u))));
  float gap = step(0.15, fract(local.x * 14.0));
  float inset = step(text_start, local.x) * step(local.x, 0.88);
  return mix(mix(colour, vec3(0.92), row * glyph * gap * inset), vec3(0.95), icon);
}

// The surface the pixel shows, for the shader's one shadeSurface call: the reveal in the wall's
// material (the sill, facing up, lighter stone), glass mirroring the sky over the room behind
// it, or the terminal's own material pattern.
LitSurface facadeTerminalSurface(FacadeHit hit, SurfacePoint s, vec3 world_normal,
                                 vec3 world_position, vec3 to_eye) {
  uint terminal = min(hit.terminal, kFacadeTerminalCount - 1u);
  uint building_material = fgWall_material(io_ids);
  uint material = wallMaterial(s.reveal ? kMaterialWall : kTerminalMaterial[terminal], building_material);
  vec3 colour = s.reveal ? io_colour.rgb : terminalColour(terminal);
  LitSurface lit = litSurface(vec3(0.0), world_normal, world_position);
  lit.sun_visibility = s.sun;
  lit.ambient_occlusion = s.ao;
  if (!s.reveal && material == kMaterialGlass) {
    vec3 v = normalize(to_eye);
    vec3 nn = normalize(world_normal);
    float cos_theta = clamp(dot(v, nn), 0.0, 1.0);
    lit.albedo = colour * 0.35;
    lit.sun_visibility = s.sun * 0.3;
    lit.emission = windowEmission(cellLight(terminal, hit.cell_key));
    lit.mirror = 0.04 + 0.96 * pow(1.0 - cos_theta, 5.0);
    lit.mirror = lit.mirror * 0.9 + 0.06;
    lit.mirror_radiance = skyRadiance(reflect(-v, nn));
    lit.wet_scale = 0.0;
    return lit;
  }
  if (s.reveal && s.normal_f.y > 0.5) lit.albedo = vec3(0.62, 0.6, 0.56);
  else lit.albedo = material == kMaterialSign ? signAlbedo(colour, hit.local, hit.cell_size)
                                              : materialAlbedo(material, colour, s.uv);
  return lit;
}

#endif
