#pragma once
// Distance levels of many objects sharing one mesh (the buildings of a city piece), built at
// upload with meshoptimizer: each object's index range gets simplified index ranges over the
// same vertices, so levels cost indices only. Unlike buildMeshLods (engine/mesh_lod.hpp), which
// simplifies one closed model towards a triangle share, this keeps each object's open border
// exactly (meshopt_SimplifyLockBorder): a roof's eaves meet the walls drawn from FacadeFrames
// bit for bit, so a simplified roof never opens a gap visible from above. General over
// MeshVertex meshes: roofs now, reconstructed meshes later.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/input/mesh.hpp"
#include "engine/mesh_lod.hpp"

namespace polis {

struct RangeLodOptions {
  // Per level after the first: the geometric error simplification may accept, the smaller of
  // a share of the object's extent (its bounding box diagonal) and an absolute bound. At
  // 600 m a pixel of a 720-line, 60 degree view spans about 1 m, at 1500 m 2.4 m, so the
  // defaults stay under a pixel at the default switch distances (FrameOptions::lod_buildings_m).
  std::array<float, 2> max_error_share{0.02f, 0.05f};
  std::array<float, 2> max_error_m{0.4f, 1.2f};
  // Levels after the first leave out the downward faces in the object's bottom plane (a
  // building's floor): they face away from every view above the base and, seen from below
  // from afar, are a horizontal sliver far under a pixel.
  bool drop_bottom_faces = true;
};

struct RangeLods {
  // The input indices, each object's triangles reordered within its range (those level 1
  // keeps first: a level that only leaves out the floor is a prefix of level 0), then the
  // simplified levels' indices (into the same vertices).
  std::vector<uint32_t> indices;
  uint32_t levels = 1;  // per object, level 0 first
  // Object r's level l at r * levels + l, into `indices`. Level 0 is the object's input range;
  // a level simplification could not reduce repeats the range of the level before (no copy).
  // A level never has more indices than the one before.
  std::vector<MeshLodLevel> ranges;

  MeshLodLevel at(std::size_t object, uint32_t level) const {
    return ranges[object * levels + level];
  }
};

// `levels` in [1, 3]: level 0 plus levels - 1 simplified ones. `objects` are index ranges of
// `indices` (triangle lists into `vertices`), must lie within it and not overlap; indices
// naming no vertex are left out of the simplified levels. Cost: each object's own size (its
// vertices are compacted first), about 7 us per building (Aachen's 35,527: 0.23-0.3 s of
// one core); objects with no vertex inside their surface skip meshoptimizer.
RangeLods buildRangeLods(std::span<const MeshVertex> vertices, std::span<const uint32_t> indices,
                         std::span<const MeshLodLevel> objects, uint32_t levels = 3,
                         const RangeLodOptions& options = {});

}  // namespace polis
