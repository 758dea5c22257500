#pragma once
// Low-poly opaque street furniture built in code, for the kinds the model kit lacks and for
// models that are missing or alpha cards: boxes and prisms with per-vertex colours, base at the
// origin, 1 m tall, Z-up, front towards -Y (as normalised glTF models), proportions in units of
// the height so one scale fits the catalogue's height.
#include "city/prop_mesh.hpp"
#include "importers/furniture_record.hpp"

namespace polis {

PropMesh buildFurnitureMesh(FurnitureKind kind);

}  // namespace polis
