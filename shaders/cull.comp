#version 450
// GPU-driven culling of one batch of objects (engine/gpu_cull.hpp), in three dispatches so the
// compacted output keeps the objects' order (draw order decides ties at equal depth, so culled
// and unculled frames stay pixel-identical):
//   count    each workgroup counts its visible objects per distance level
//   scan     one workgroup turns the group counts into output offsets and totals
//   scatter  each workgroup ranks its visible objects and copies their payloads
// Instances are compacted per level (one instanced draw per level); commands into one list
// whatever their level, each object's command for its level (one count draw).
// The count and scatter phases classify with the same code on the same inputs, so they agree.
#extension GL_GOOGLE_include_directive : require

#include "shared/culling.h"

layout(local_size_x = kCullGroupSize) in;

layout(set = 0, binding = kCullObjectsBinding, std430) readonly buffer Objects {
  CullObject objects[];
};
layout(set = 0, binding = kCullSourceBinding, std430) readonly buffer Source { uint source[]; };
layout(set = 0, binding = kCullOutputBinding, std430) writeonly buffer Output { uint output_words[]; };
layout(set = 0, binding = kCullStateBinding, std430) buffer State { CullState state; };
layout(set = 0, binding = kCullGroupsBinding, std430) buffer Groups { uvec4 groups[]; };

layout(push_constant) uniform Push { CullParams p; };

const uint kNotDrawn = 0xffffffffu;
const uint kLevelBits = 10u;  // a group's per-level rank fits (<= 256)

shared uint s_counts[kCullMaxLods];
shared uint s_bins[kCullMaxBins];
shared uint s_scan[kCullGroupSize];
shared uvec4 s_scan4[kCullGroupSize];

uint levelCount() { return p.params.z & 0xffu; }
uint mode() { return (p.params.z >> 8u) & 0xffu; }
uint binCount() { return p.params.z >> 16u; }

// kNotDrawn, or the distance level of object i.
uint classify(uint i) {
  if (i >= p.params.x) return kNotDrawn;
  vec3 lo = objects[i].lo.xyz, hi = objects[i].hi.xyz;
  if (lo.x > hi.x) return kNotDrawn;
  if (p.eye.w != 0.0) {
    for (int k = 0; k < 5; ++k) {
      vec4 plane = p.planes[k];
      // The box corner furthest along the plane's normal (engine/frustum.cpp's test).
      vec3 c = vec3(plane.x >= 0.0 ? hi.x : lo.x, plane.y >= 0.0 ? hi.y : lo.y,
                    plane.z >= 0.0 ? hi.z : lo.z);
      if (dot(plane.xyz, c) + plane.w < 0.0) return kNotDrawn;
    }
  }
  vec3 gap = max(max(lo - p.eye.xyz, p.eye.xyz - hi), vec3(0.0));
  float d = length(gap);
  uint level = d >= p.lod.y ? 2u : d >= p.lod.x ? 1u : 0u;
  return min(level, levelCount() - 1u);
}

void countPhase() {
  uint t = gl_LocalInvocationID.x;
  if (t < kCullMaxLods) s_counts[t] = 0u;
  if (t < kCullMaxBins) s_bins[t] = 0u;
  barrier();
  uint i = gl_GlobalInvocationID.x;
  uint level = classify(i);
  if (level != kNotDrawn) {
    atomicAdd(s_counts[level], 1u);
    if (binCount() > 1u) atomicAdd(s_bins[min(uint(objects[i].lo.w), kCullMaxBins - 1u)], 1u);
  }
  barrier();
  if (t == 0u) groups[gl_WorkGroupID.x] = uvec4(s_counts[0], s_counts[1], s_counts[2], 0u);
  if (t < binCount() && s_bins[t] != 0u) atomicAdd(state.bin_counts[t], s_bins[t]);
}

// Level 0's command per bin: the objects are sorted by bin and the output keeps their order,
// so each bin's visible objects are one stretch of it.
void writeBinCommands() {
  uint first = 0u;
  for (uint b = 0u; b < binCount(); ++b) {
    uint n = state.bin_counts[b];
    for (uint w = 0u; w < 5u; ++w) state.bin_commands[b * 5u + w] = state.commands[w];
    state.bin_commands[b * 5u + 1u] = n;
    state.bin_commands[b * 5u + 3u] = first;  // firstInstance of a VkDrawIndirectCommand
    state.bin_counts[b] = 0u;  // ready for the next frame's count phase
    first += n;
  }
}

// One workgroup: exclusive prefix sums of the group counts, per level, in place.
void scanPhase() {
  uint t = gl_LocalInvocationID.x;
  uint group_count = (p.params.x + kCullGroupSize - 1u) / kCullGroupSize;
  uint chunk = (group_count + kCullGroupSize - 1u) / kCullGroupSize;
  uint first = min(t * chunk, group_count), last = min(first + chunk, group_count);
  uvec4 sum = uvec4(0u);
  for (uint g = first; g < last; ++g) sum += groups[g];
  s_scan4[t] = sum;
  barrier();
  for (uint offset = 1u; offset < kCullGroupSize; offset <<= 1u) {
    uvec4 add = t >= offset ? s_scan4[t - offset] : uvec4(0u);
    barrier();
    s_scan4[t] += add;
    barrier();
  }
  uvec4 running = s_scan4[t] - sum;
  for (uint g = first; g < last; ++g) {
    uvec4 n = groups[g];
    groups[g] = running;
    running += n;
  }
  if (t == kCullGroupSize - 1u) {
    uvec4 total = s_scan4[t];
    if (mode() == kCullModeInstances) {
      state.counts = uvec4(total.xyz, 1u);
      for (uint l = 0u; l < kCullMaxLods; ++l) state.commands[l * 5u + 1u] = total[l];
      if (binCount() > 1u) writeBinCommands();
    } else {
      // One list of commands: x, the draw count, is every object drawn.
      state.counts = uvec4(total.x + total.y + total.z, total.y, total.z, 1u);
      state.drawn_indices = 0u;  // the scatter phase sums them
    }
  }
}

void scatterPhase() {
  uint t = gl_LocalInvocationID.x;
  uint i = gl_GlobalInvocationID.x;
  uint level = classify(i);
  uint mine = level == kNotDrawn ? 0u : 1u << (level * kLevelBits);
  s_scan[t] = mine;
  barrier();
  for (uint offset = 1u; offset < kCullGroupSize; offset <<= 1u) {
    uint add = t >= offset ? s_scan[t - offset] : 0u;
    barrier();
    s_scan[t] += add;
    barrier();
  }
  if (level == kNotDrawn) return;
  uint stride = p.params.y;
  uint before = s_scan[t] - mine;
  uint from, to;
  if (mode() == kCullModeInstances) {
    uint rank = (before >> (level * kLevelBits)) & ((1u << kLevelBits) - 1u);
    uint slot = groups[gl_WorkGroupID.x][level] + rank;
    from = i * stride;
    to = (level * p.params.x + slot) * stride;
  } else {
    // Commands of every level in one list, in the objects' order: the rank counts the visible
    // objects before this one at any level; the source holds one command per level.
    uint mask = (1u << kLevelBits) - 1u;
    uint rank = (before & mask) + ((before >> kLevelBits) & mask) + (before >> (2u * kLevelBits));
    uvec4 offsets = groups[gl_WorkGroupID.x];
    uint slot = offsets.x + offsets.y + offsets.z + rank;
    from = (i * levelCount() + level) * stride;
    to = slot * stride;
    atomicAdd(state.drawn_indices, source[from]);
  }
  for (uint w = 0u; w < stride; ++w) output_words[to + w] = source[from + w];
}

void main() {
  uint phase = p.params.w;
  if (phase == kCullPhaseCount) countPhase();
  else if (phase == kCullPhaseScan) scanPhase();
  else scatterPhase();
}
