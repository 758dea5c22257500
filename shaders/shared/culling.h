// GPU-driven culling (engine/gpu_cull, shaders/cull.comp): object bounds in, compacted payloads
// (draw commands or instances) and counts out. Shared by C++ and GLSL.
#ifndef POLIS_SHARED_CULLING_H
#define POLIS_SHARED_CULLING_H

#include "types.h"

POLIS_GPU_BEGIN

POLIS_CONSTANT(uint, kCullGroupSize, 256)
// Distance levels: level l holds objects nearer than lod.l (level kCullMaxLods - 1: the rest).
POLIS_CONSTANT(uint, kCullMaxLods, 3)
// Bins (kCullModeInstances): objects sorted by a bin the caller gives in CullObject::lo.w
// (a whole number below kCullMaxBins) get one command per bin over their stretch of the
// compacted output, so one batch can be drawn bin by bin with a pipeline each. Bin commands
// are non-indexed draws (VkDrawIndirectCommand, the template's first four words).
POLIS_CONSTANT(uint, kCullMaxBins, 16)
// Payloads are copied word by word; the largest is a FacadeInstance.
POLIS_CONSTANT(uint, kCullMaxPayloadWords, 20)
// CullParams::mode: each object's payload is a VkDrawIndexedIndirectCommand per level, the one
// of its level drawn through the count (buildings, terrain), or an instance whose level's
// template command gets the count as its instanceCount (walls, trees).
POLIS_CONSTANT(uint, kCullModeCommands, 0)
POLIS_CONSTANT(uint, kCullModeInstances, 1)
POLIS_CONSTANT(uint, kCullPhaseCount, 0)
POLIS_CONSTANT(uint, kCullPhaseScan, 1)
POLIS_CONSTANT(uint, kCullPhaseScatter, 2)

// Bindings of the cull set (std430 storage buffers).
POLIS_CONSTANT(uint, kCullObjectsBinding, 0)   // CullObject[object_count]
// Payload words: object i at i * stride; commands: level l of object i at
// (i * levels + l) * stride.
POLIS_CONSTANT(uint, kCullSourceBinding, 1)
// Instances: level l at l * object_count * stride; commands: one list at 0.
POLIS_CONSTANT(uint, kCullOutputBinding, 2)
POLIS_CONSTANT(uint, kCullStateBinding, 3)     // CullState
POLIS_CONSTANT(uint, kCullGroupsBinding, 4)    // uvec4 per workgroup: count, then offset per level

// Axis-aligned bounds, local metres; an object with lo.x > hi.x is never drawn. lo.w: its
// bin (batches with bins), else unused.
struct CullObject {
  vec4 lo;
  vec4 hi;
};

struct CullState {
  uvec4 counts;        // kCullModeInstances: xyz, objects drawn per level; kCullModeCommands:
                       // x, all objects drawn (the draw count), y and z, of them at levels 1
                       // and 2; w: 1, the draw count of each level's command (instances)
  uint commands[20];   // kCullModeInstances: per level a 5-word command template; word 1 is
                       // the instance count the scan writes
  uint drawn_indices;  // kCullModeCommands: the index counts of the drawn commands, summed
  uint pad[3];
  // With bins: visible objects per bin (the count phase adds, the scan reads and clears), and
  // per bin level 0's command over that bin's stretch of the output (instance count, first
  // instance).
  uint bin_counts[16];
  uint bin_commands[80];
};

// Push constants (128 bytes, the guaranteed minimum).
struct CullParams {
  vec4 planes[5];  // left, right, bottom, top, near: inside where dot(xyz, p) + w >= 0
  vec4 eye;        // xyz: camera position; w: 1 to test the frustum, 0 to keep everything
  vec4 lod;        // x, y: level switch distances (m); z, w unused
  uvec4 params;    // x: object count; y: payload stride (words); z: level count | mode << 8 |
                   // bin count << 16; w: phase
};

POLIS_GPU_END

#endif
