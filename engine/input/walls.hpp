#pragma once
// Walls as the facade module draws them: one packed gpu::FacadeInstance per wall quad (what
// its grammar shader reads; shaders/shared/facade_layout.h), each in a shader bin. Bin b below
// the size of the table given with the facade shader draws with the shader specialized to
// that table's grammar; every other bin with the unspecialized shader.
#include <cstdint>
#include <span>

#include <glm/vec3.hpp>

#include "shaders/shared/facade_layout.h"

namespace polis {

// The wall quad's corners as facade.vert draws them: its start at the base, its end at the eaves.
inline glm::vec3 wallStartBase(const gpu::FacadeInstance& wall) { return glm::vec3(wall.start); }
inline glm::vec3 wallEndTop(const gpu::FacadeInstance& wall) {
  return {wall.end.x, wall.end.y, wall.start.w};
}

struct WallsInput {
  std::span<const gpu::FacadeInstance> walls;
  std::span<const uint8_t> bins;  // one per wall, each below bin_count
  uint32_t bin_count = 1;         // at most gpu::kCullMaxBins
};

}  // namespace polis
