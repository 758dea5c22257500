#pragma once
// Polygon-with-holes triangulation (CGAL constrained Delaunay, private to city/).
#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <vector>

#include "importers/building_record.hpp"

namespace polis {

struct Triangulation {
  std::vector<glm::dvec2> points;
  // Per point: index of the input vertex it came from (outer ring first, then each hole in
  // order), or -1 for points the triangulation created where input edges cross.
  std::vector<int32_t> source;
  std::vector<std::array<uint32_t, 3>> triangles;  // counter-clockwise
};

// Triangulates the region inside the outer ring and outside the holes (even-odd nesting, so
// the orientation of the rings does not matter). Duplicate and collinear vertices are merged
// or kept as the triangulation sees fit; crossing edges are split. Returns false when no
// triangle lies inside (degenerate input) or CGAL reported an error.
bool triangulatePolygon(const Polygon& polygon, Triangulation& out);

// Same for one ring given as points (used for skeleton faces).
bool triangulateRing(const Ring& ring, Triangulation& out);

}  // namespace polis
