#pragma once
// Low-poly opaque street furniture built in code, for the kinds the model kit lacks and for
// models that are missing or alpha cards: boxes and prisms with per-vertex colours, base at the
// origin, 1 m tall, Z-up, front towards -Y (as normalised glTF models), proportions in units of
// the height so one scale fits the catalogue's height.
#include <cstdint>
#include <vector>

#include "city/city_mesh.hpp"
#include "importers/furniture_record.hpp"

namespace polis {

struct FurnitureMesh {
  std::vector<CityVertex> vertices;
  std::vector<uint32_t> indices;  // counter-clockwise seen from outside
};

FurnitureMesh buildFurnitureMesh(FurnitureKind kind);

}  // namespace polis
