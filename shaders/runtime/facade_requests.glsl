// Detail requests from the grammar colour pass (after facade_materials.glsl): the first visible pixel of a cell whose
// terminal names an asset (within the asset's LOD distance) appends one DetailInstance; the
// other pixels of that cell find its key in the hash set. Needs the composer's kAsset* tables.
#ifndef POLIS_FACADE_REQUESTS_GLSL
#define POLIS_FACADE_REQUESTS_GLSL

#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_vote : require

#include "shared/facade_detail.h"

layout(set = kDetailSet, binding = kDetailHashBinding, std430) buffer DetailHash {
  uint slots[];
} detail_hash;

layout(set = kDetailSet, binding = kDetailRequestsBinding, std430) buffer DetailRequests {
  DetailRequestHeader header;
  DetailInstance items[];
} detail_requests;

uint detailHash(uint v) {
  uint s = v * 747796405u + 2891336453u;
  uint w = ((s >> ((s >> 28u) + 4u)) ^ s) * 277803737u;
  return (w >> 22u) ^ w;
}

// The wall is named by its corners, which no two walls share in the same direction and size.
uint detailKey(uint cell_key) {
  uint h = detailHash(floatBitsToUint(io_start.x));
  h = detailHash(h ^ floatBitsToUint(io_start.y));
  h = detailHash(h ^ floatBitsToUint(io_size.x) ^ (floatBitsToUint(io_normal.x) >> 7));
  return detailHash(h ^ cell_key) | 1u;
}

// The asset the terminal asks for when it is within that asset's LOD distance, else 0.
uint requestedAsset(FacadeHit hit) {
  uint asset = kTerminalAsset[min(hit.terminal, kFacadeTerminalCount - 1u)];
  if (asset == 0u || asset >= kAssetSlots) return 0u;
  float lod = kAssetLodM[asset];
  if (lod <= 0.0 || distance(frame.camera_position.xyz, io_world_position) > lod) return 0u;
  return asset;
}

// The cell's instance, appended once its key claimed a slot. Requests past the buffer's end
// only count (the header's count minus the capacity is what was dropped).
void appendInstance(FacadeHit hit, uint asset) {
  uint i = atomicAdd(detail_requests.header.count, 1u);
  if (i >= kDetailMaxInstances) return;
  vec3 t = vec3(-io_normal.y, io_normal.x, 0.0);
  float y0 = hit.cell_min.y, y_scale = hit.cell_size.y;
  if (kAssetAnchor[asset] == 1u) y_scale = kAssetNominalH[asset];
  if (kAssetAnchor[asset] == 2u) {
    y_scale = kAssetNominalH[asset];
    y0 = hit.cell_min.y + hit.cell_size.y - y_scale;
  }
  DetailInstance d;
  d.origin = vec4(io_start + t * hit.cell_min.x + vec3(0.0, 0.0, y0), float(asset));
  d.along = vec4(t * hit.cell_size.x, y_scale);
  // Signs keep their shop's colour; everything else lines its reveals with the wall's.
  uint terminal = min(hit.terminal, kFacadeTerminalCount - 1u);
  // w: the window's light code, so the mesh's glass glows like the flat pass's would.
  d.colour = vec4(kTerminalMaterial[terminal] == kMaterialSign ? terminalColour(terminal)
                                                               : io_colour.rgb,
                  float(cellLight(terminal, hit.cell_key)));
  detail_requests.items[i] = d;
}

// Open addressing: the cell's first visible pixel claims a slot; the others find their key
// in it. On CPU devices every branch of a shader runs for every lane under a mask and each
// atomic or scattered store is a scalar loop over the lanes, so the shader has exactly one
// compare-and-swap (in the probing loop, which ends when every lane has its answer) and one
// append, however the request was reached.
void insertRequest(FacadeHit hit, uint asset, uint key) {
  uint slot = key & (kDetailHashSlots - 1u);
  bool claimed = false;
  for (int probe = 0; probe < 8; ++probe) {
    uint previous = atomicCompSwap(detail_hash.slots[slot], 0u, key);
    claimed = previous == 0u;
    if (claimed || previous == key) break;
    slot = (slot + 1u) & (kDetailHashSlots - 1u);
  }
  if (claimed) appendInstance(hit, asset);
}

// For pixels shaded in isolation (the proxy volumes' ray samples).
void requestDetail(FacadeHit hit) {
  uint asset = requestedAsset(hit);
  if (asset != 0u) insertRequest(hit, asset, detailKey(hit.cell_key));
}

// The hash set's atomics are the costly part of a request (a scalar loop over the lanes on CPU
// devices), and the pixels of a 2x2 quad nearly always share their cell: a pixel whose quad
// partner asks for the same cell stays quiet. Fine derivatives compare the partners' keys
// (16-bit halves, exact in float). The top-left pixel always asks; the others defer to their
// partner along x (the top row's partner is the top-left; the bottom-right's, the bottom-left,
// which asks for that cell itself or defers to the top-left with the same key); the
// bottom-left defers to the top-left along y. Helpers have key 0 and never ask. Needs uniform
// control flow (derivatives).
void requestDetailOncePerQuad(FacadeHit hit) {
  uint asset = gl_HelperInvocation ? 0u : requestedAsset(hit);
  uint key = asset != 0u ? detailKey(hit.cell_key) : 0u;  // keys are odd: 0 is "none"
  vec2 halves = vec2(float(key & 0xFFFFu), float(key >> 16));
  bool same_along_x = all(equal(dFdxFine(halves), vec2(0.0)));
  bool same_along_y = all(equal(dFdyFine(halves), vec2(0.0)));
  bool right = (int(gl_FragCoord.x) & 1) == 1, bottom = (int(gl_FragCoord.y) & 1) == 1;
  bool deferred = right ? same_along_x : (bottom && same_along_y);
  // Most subgroups lie inside one cell: a single lane asks for all of them.
  bool ask = subgroupAllEqual(key) ? subgroupElect() : !deferred;
  if (key != 0u && ask) insertRequest(hit, asset, key);
}

#endif
