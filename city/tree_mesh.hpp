#pragma once
// Low-poly opaque tree meshes built in code: a trunk prism and a crown (an ellipsoid for
// broadleaved trees, a cone for conifers), base at the origin, 1 m tall, Z-up, per-vertex
// colours. The stand-in for models whose shape lives in an alpha texture, which the renderer
// does not draw (Kenney's trees are such picture cards).
#include "city/prop_mesh.hpp"
#include "city/vegetation.hpp"

namespace polis {

PropMesh buildTreeMesh(TreeModel model);

}  // namespace polis
