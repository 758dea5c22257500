// Detail requests from the grammar colour pass (after facade_materials.glsl): the first visible pixel of a cell whose
// terminal names an asset (within the asset's LOD distance) appends one DetailInstance; the
// other pixels of that cell find its key in the hash set. Needs the composer's kAsset* tables.
#ifndef POLIS_FACADE_REQUESTS_GLSL
#define POLIS_FACADE_REQUESTS_GLSL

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

void requestDetail(FacadeHit hit) {
  uint asset = kTerminalAsset[min(hit.terminal, kFacadeTerminalCount - 1u)];
  if (asset == 0u || asset >= kAssetSlots) return;
  float lod = kAssetLodM[asset];
  if (lod <= 0.0 || distance(frame.camera_position.xyz, io_world_position) > lod) return;
  uint key = detailKey(hit.cell_key);
  uint slot = key & (kDetailHashSlots - 1u);
  for (int probe = 0; probe < 8; ++probe) {
    uint previous = atomicCompSwap(detail_hash.slots[slot], 0u, key);
    if (previous == key) return;
    if (previous == 0u) {
      uint i = atomicAdd(detail_requests.header.count, 1u);
      if (i >= kDetailMaxInstances) {
        atomicAdd(detail_requests.header.dropped, 1u);
        return;
      }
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
      return;
    }
    slot = (slot + 1u) & (kDetailHashSlots - 1u);
  }
}

#endif
