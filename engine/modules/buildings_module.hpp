#pragma once
// Buildings' roofs and floors (their walls are the facade module's): a mesh whose objects are
// the buildings, culled one by one and simplified by distance (levels 1 and 2, range_lod.hpp),
// arriving whole, streamed in pieces or as keyed tiles (static_mesh_module.hpp).
#include <cstdint>
#include <limits>

#include <glm/vec3.hpp>

#include "engine/input/mesh.hpp"
#include "engine/module_registry.hpp"
#include "engine/modules/module_slot.hpp"

namespace polis {

// The bounds of everything a module was given since it was cleared: what the flat ground
// covers. Replacing a piece never shrinks them (a tile's buildings keep their footprints).
struct GrowingBounds {
  glm::vec3 min{std::numeric_limits<float>::max()};
  glm::vec3 max{-std::numeric_limits<float>::max()};
  bool empty() const { return min.x > max.x; }
  void add(const glm::vec3& p);
};

class BuildingsModule final : public ModuleSlot {
 public:
  static constexpr ModuleRegistration kRegistration{"buildings", draw_order::kBuildings};
  explicit BuildingsModule(GpuContext& gpu) : ModuleSlot(gpu, kRegistration.name.data()) {}
  // Drops every building.
  void clear();
  // Uploads one piece through the staging ring without waiting.
  void append(const MeshInput& mesh);
  // The piece called `key` (a tile), replacing the one of that key in its place; an empty mesh
  // removes it. Returns the device bytes allocated for it, what a memory budget counts.
  uint64_t setPiece(uint64_t key, const MeshInput& mesh);
  void removePiece(uint64_t key);
  const GrowingBounds& bounds() const { return bounds_; }

 private:
  GrowingBounds bounds_;
};

}  // namespace polis
