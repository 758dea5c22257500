#version 450
// Compacts the colour pass's detail requests into one instanced indirect draw per asset:
// phase 0 counts requests per asset, phase 1 (one invocation) turns counts into instance
// ranges and draw commands, phase 2 scatters each request into its asset's range.
#extension GL_GOOGLE_include_directive : require

#include "shared/facade_detail.h"

layout(local_size_x = 64) in;

layout(set = 0, binding = 0, std430) readonly buffer Requests {
  DetailRequestHeader header;
  DetailInstance items[];
} requests;
layout(set = 0, binding = 1, std430) readonly buffer Assets { DetailAssetDraw draws[]; } assets;
// VkDrawIndexedIndirectCommand: indexCount, instanceCount, firstIndex, vertexOffset, firstInstance.
layout(set = 0, binding = 2, std430) writeonly buffer Commands { uint words[]; } commands;
layout(set = 0, binding = 3, std430) buffer Counters {
  uint count[kDetailMaxAssets];
  uint first[kDetailMaxAssets];
  uint cursor[kDetailMaxAssets];
  uint total;
} counters;
layout(set = 0, binding = 4, std430) writeonly buffer Instances { DetailInstance items[]; } instances;

layout(push_constant) uniform Push {
  uint phase;
  uint asset_count;  // draws written: asset ids 1 .. asset_count
} push;

uint requestCount() { return min(requests.header.count, kDetailMaxInstances); }

uint assetOf(uint i) {
  return min(uint(requests.items[i].origin.w + 0.5), kDetailMaxAssets - 1u);
}

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (push.phase == 0u) {
    if (i < requestCount()) atomicAdd(counters.count[assetOf(i)], 1u);
    return;
  }
  if (push.phase == 1u) {
    if (i != 0u) return;
    uint first = 0u;
    for (uint a = 1u; a <= push.asset_count; ++a) {
      uint n = counters.count[a];
      counters.first[a] = first;
      counters.cursor[a] = 0u;
      uint c = (a - 1u) * 5u;
      commands.words[c + 0u] = assets.draws[a].index_count;
      commands.words[c + 1u] = assets.draws[a].index_count > 0u ? n : 0u;
      commands.words[c + 2u] = assets.draws[a].first_index;
      commands.words[c + 3u] = assets.draws[a].vertex_offset;
      commands.words[c + 4u] = first;
      first += n;
    }
    counters.total = first;
    // The draw count after the commands (the detail pass draws through a count buffer).
    commands.words[kDetailMaxAssets * 5u] = push.asset_count;
    return;
  }
  if (i >= requestCount()) return;
  uint a = assetOf(i);
  if (a == 0u || a > push.asset_count) return;
  instances.items[counters.first[a] + atomicAdd(counters.cursor[a], 1u)] = requests.items[i];
}
