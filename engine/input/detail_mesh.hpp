#pragma once
// Detail meshes (windows, doors, balconies) that the facade module instances over the cells
// its grammar shader finds visible: triangles in cell space, each vertex naming the material
// the detail shaders light it with (shaders/shared/facade_detail.h, kDetailMaterial*).
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace polis {

struct DetailVertex {
  glm::vec3 position{0};      // cell space
  glm::vec3 normal{0, 0, 1};  // unit, cell space
  uint32_t material = 0;      // gpu::kDetailMaterial* value
};

struct DetailMesh {
  std::vector<DetailVertex> vertices;
  std::vector<uint32_t> indices;  // triangle list, counter-clockwise seen from outside
  glm::vec3 bounds_min{0}, bounds_max{0};
};

}  // namespace polis
