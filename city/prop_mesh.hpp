#pragma once
// A small mesh drawn once per instance (trees, street furniture): base at the origin, 1 m
// tall, Z-up, per-vertex colours. Built in code (city/tree_mesh, city/furniture_mesh) or
// loaded from glTF, then placed by the instanced module.
#include <cstdint>
#include <vector>

#include "city/city_mesh.hpp"

namespace polis {

struct PropMesh {
  std::vector<CityVertex> vertices;
  std::vector<uint32_t> indices;  // counter-clockwise seen from outside
};

}  // namespace polis
