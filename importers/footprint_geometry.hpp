#pragma once
// Small planar helpers on footprint rings and polygons (local metres, see building_record.hpp).
// Used by the importers to normalise rings and by the building:part replacement test.
#include <glm/vec2.hpp>
#include <optional>

#include "importers/building_record.hpp"

namespace polis {

// Shoelace area: positive for counter-clockwise rings, negative for clockwise ones.
double signedArea(const Ring& ring);

// Even-odd test; points exactly on the boundary may go either way (use the tolerance variant).
bool pointInRing(const Ring& ring, glm::dvec2 p);

// Shortest distance from `p` to the ring's edges.
double distanceToRing(const Ring& ring, glm::dvec2 p);

// True when `p` lies inside the outer ring or within `tolerance_m` of it, and not deeper than
// `tolerance_m` inside any hole.
bool pointInPolygon(const Polygon& polygon, glm::dvec2 p, double tolerance_m);

// A point well inside the polygon (inside the outer ring, outside every hole): of the interior
// spans on a few horizontal scanlines, the span midpoint farthest from any edge. Unlike the
// centroid it also works for L, U and courtyard shapes. O(scanlines x spans x vertices).
// nullopt for degenerate polygons (no interior).
std::optional<glm::dvec2> interiorPoint(const Polygon& polygon);

}  // namespace polis
