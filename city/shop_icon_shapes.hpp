#pragma once
// The shop pictograms as signed distance fields: simple vector primitives (circles, rounded
// rectangles, polygons, strokes) combined by union and difference. Distances are in cell
// units, point p in [0, 1]^2 with y down (as the atlas image is stored), negative inside.
// Shapes stay inside [0.08, 0.92]^2, within the atlas's transparent margin.
#include <glm/vec2.hpp>

#include "grammar/shop_kinds.hpp"

namespace polis {

float shopIconDistance(grammar::ShopIcon icon, glm::vec2 p);

}  // namespace polis
