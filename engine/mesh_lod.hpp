#pragma once
// Distance levels of a mesh (meshoptimizer simplification at load): level 0 is the mesh as
// given, each further level a simplified index list over the same vertices, so all levels
// share one vertex buffer and differ only in the index range they draw. General over
// MeshVertex meshes: trees and furniture now, reconstructed meshes later.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/input/mesh.hpp"

namespace polis {

struct MeshLodLevel {
  uint32_t first_index = 0;  // into MeshLods::indices
  uint32_t index_count = 0;
};

struct MeshLods {
  std::vector<uint32_t> indices;    // every level's triangles, level after level
  std::vector<MeshLodLevel> levels;  // level 0 first; empty for an empty mesh
};

struct MeshLodOptions {
  // Share of level 0's triangles each further level aims for, and the error meshoptimizer may
  // accept for it (relative to the mesh's extent): one entry per level after the first.
  std::array<float, 2> triangle_ratio{0.4f, 0.15f};
  std::array<float, 2> max_error{0.05f, 0.12f};
};

// Levels 0 .. triangle_ratio.size(). Simplification welds vertices by position first (normals
// and colours are per face on the tree and furniture models), keeps each welded vertex's first
// attributes, and falls back to meshopt_simplifySloppy when the topology-preserving pass stalls
// above 1.5x its target. A level never has more triangles than the one before. `indices` must
// be a triangle list into `vertices`.
MeshLods buildMeshLods(std::span<const MeshVertex> vertices, std::span<const uint32_t> indices,
                       const MeshLodOptions& options = {});

}  // namespace polis
