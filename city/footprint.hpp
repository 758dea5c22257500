#pragma once
// Footprint geometry helpers shared by the spec resolver and the mesh generators (private to
// city/). Coordinates are local metres (x east, y north); rings carry no closing point.
#include <glm/vec2.hpp>
#include <string>
#include <vector>

#include "importers/building_record.hpp"

namespace polis::footprint {

// Twice the signed area; positive for counter-clockwise rings.
double signedArea2(const Ring& ring);
double area(const Polygon& polygon);  // outer minus holes, >= 0 for valid polygons
glm::dvec2 areaCentroid(const Ring& ring);

// Removes non-finite points, consecutive near-duplicates, collinear vertices and spikes
// (vertices where the outline folds back on itself). Returns false when fewer than three
// vertices or no area remain.
bool cleanRing(Ring& ring);

// True when no two edges of the rings cross or touch (adjacent edges may share their vertex).
// Uses a uniform grid for large rings so a 10,000-vertex relation stays linear-ish.
bool ringsAreSimple(const std::vector<const Ring*>& rings);

bool pointInRing(const Ring& ring, glm::dvec2 p);

// Cleans, orients (outer CCW, holes CW) and validates. Holes that are degenerate, cross the
// outline or another hole, or lie outside the outline are dropped; each problem is appended to
// `problems` as one human-readable phrase. Returns false when the outer ring is unusable.
bool repairPolygon(Polygon& polygon, std::vector<std::string>& problems);

// Minimum-area enclosing rectangle of the points (rotating calipers on the convex hull).
struct OrientedBox {
  glm::dvec2 centre{0};
  glm::dvec2 long_axis{1, 0};   // unit, along the longer side
  glm::dvec2 short_axis{0, 1};  // unit, long_axis rotated +90 degrees
  double long_m = 0;
  double short_m = 0;
};
OrientedBox orientedBox(const Ring& ring);

std::vector<glm::dvec2> convexHull(std::vector<glm::dvec2> points);  // CCW, no collinear points

// True when every edge of `ring` (CCW) sees `centre` strictly on its left: a fan from the
// centre then covers the ring without overlaps.
bool isStarShapedAbout(const Ring& ring, glm::dvec2 centre);

}  // namespace polis::footprint
