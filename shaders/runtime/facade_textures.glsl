// Textures of the facade colour shader (engine/modules/facade_textures): the baked far LOD of
// the detail assets and the shop sign icons. Needs the composer's kAsset* and kShopIcon tables.
#ifndef POLIS_FACADE_TEXTURES_GLSL
#define POLIS_FACADE_TEXTURES_GLSL

#include "shared/facade_detail.h"

layout(set = kDetailSet, binding = kDetailBakeBinding) uniform sampler2DArray detail_bake;
layout(set = kDetailSet, binding = kDetailIconsBinding) uniform sampler2D shop_icons;

// Baked detail starts a little inside the LOD distance, so no cell shows neither mesh nor bake.
const float kBakeOverlapShare = 0.9;
const float kSignIconPadM = 0.12;  // between the sign's left end and its icon

// Where `uv` (facade metres) falls in the asset's own space for the cell, as the detail pass
// places it (facade_requests.glsl); y outside [0, 1]: above or below a bottom / top asset.
vec2 assetCoordinates(uint asset, vec2 uv, vec2 cell_min, vec2 cell_size, out vec2 metres_per_unit) {
  float y0 = cell_min.y, height = cell_size.y;
  if (kAssetAnchor[asset] == 1u) height = kAssetNominalH[asset];
  if (kAssetAnchor[asset] == 2u) {
    height = kAssetNominalH[asset];
    y0 = cell_min.y + cell_size.y - height;
  }
  metres_per_unit = vec2(cell_size.x, height);
  return vec2((uv.x - cell_min.x) / cell_size.x, (uv.y - y0) / height);
}

// Beyond its LOD distance an asset's mesh is not drawn; its baked coverage paints frames,
// doors, stone and railings over the flat terminal instead (glass and linings stay the flat
// pass's own): the covered share of the surface takes the bake's albedo, facing out of the
// wall, in full light. Filtered with the wall point's own derivatives, so cell edges do not
// jump mips.
void withBakedDetail(inout LitSurface lit, FacadeHit hit, vec2 uv, vec3 wall_normal) {
  uint asset = kTerminalAsset[min(hit.terminal, kFacadeTerminalCount - 1u)];
  if (asset == 0u || asset >= kAssetSlots || kAssetLodM[asset] <= 0.0) return;
  if (distance(frame.camera_position.xyz, lit.position) < kAssetLodM[asset] * kBakeOverlapShare)
    return;
  vec2 metres;
  vec2 a = assetCoordinates(asset, uv, hit.cell_min, hit.cell_size, metres);
  if (any(lessThan(a, vec2(0.0))) || any(greaterThan(a, vec2(1.0)))) return;
  vec2 texel = vec2(a.x, 1.0 - a.y);
  vec2 dx = dFdx(uv) / metres * vec2(1.0, -1.0), dy = dFdy(uv) / metres * vec2(1.0, -1.0);
  vec4 c = textureGrad(detail_bake, vec3(texel, float(asset)), dx, dy);
  float total = c.r + c.g + c.b + c.a;
  float covered = min(total, 1.0);
  if (covered <= 0.0) return;
  vec3 albedo = (c.r * vec3(0.80, 0.79, 0.76) + c.g * vec3(0.24, 0.15, 0.09) +
                 c.b * vec3(0.66, 0.63, 0.57) + c.a * vec3(0.16, 0.16, 0.17)) / max(total, 1e-4);
  lit.albedo = mix(lit.albedo, albedo, covered);
  lit.normal = mix(normalize(lit.normal), wall_normal, covered);
  lit.sun_visibility = mix(lit.sun_visibility, 1.0, covered);
  lit.ambient_occlusion = mix(lit.ambient_occlusion, 1.0, covered);
  lit.emission *= 1.0 - covered;
  lit.mirror *= 1.0 - covered;
  lit.wet_scale = mix(lit.wet_scale, 1.0, covered);
  setSurface(mix(g_surface_roughness, kDefaultRoughness, covered),
             mix(g_surface_metalness, c.a / max(total, 1e-4), covered));
}

// The shop kind's pictogram (white, city/shop_icon_atlas) in a square at the sign's left end;
// 0 where there is none. `local`: the sign cell's own coordinates, `size` its metres.
float signIcon(vec2 local, vec2 size) {
  uint shop = min(fgWall_shop_kind(io_ids), kShopKindCount - 1u);
  if (shop == 0u) return 0.0;
  float side = size.y;
  float u = (local.x * size.x - kSignIconPadM) / side;
  if (u < 0.0 || u > 1.0 || size.x < side * 2.0) return 0.0;
  uint icon = kShopIcon[shop];
  vec2 cell = vec2(float(icon % kShopIconColumns), float(icon / kShopIconColumns));
  vec2 atlas = (cell + vec2(u, 1.0 - local.y)) / vec2(float(kShopIconColumns), float(kShopIconRows));
  return texture(shop_icons, atlas).a;
}

#endif
