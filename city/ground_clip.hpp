#pragma once
// Clipper (polyclipping 6) helpers for the ground layers, private to city/: buffering street
// centrelines into surfaces, union and difference of whole layers, conversion back to
// polygons with holes, and cutting into cells for terrain draping.
// Clipper works on integers: coordinates are local metres x kScale (millimetres), which
// covers +-9e12 km, far more than any scene.
#include <cstdint>
#include <glm/vec2.hpp>
#include <polyclipping/clipper.hpp>
#include <vector>

#include "importers/building_record.hpp"

namespace polis::clip {

using ClipperLib::Path;
using ClipperLib::Paths;

inline constexpr double kScale = 1000.0;
// Maximum deviation of round joins and caps from the true arc: 5 cm is invisible at street
// scale and keeps a 6 m road's end cap to about 17 vertices.
inline constexpr double kArcToleranceM = 0.05;

ClipperLib::IntPoint toInt(glm::dvec2 p);
glm::dvec2 toMetres(const ClipperLib::IntPoint& p);

// Integer bounding box of paths (empty when min > max).
struct Box {
  ClipperLib::cInt min_x = INT64_MAX, min_y = INT64_MAX;
  ClipperLib::cInt max_x = INT64_MIN, max_y = INT64_MIN;
  bool empty() const { return min_x > max_x; }
  void add(const Paths& paths);
  void add(const Box& other);
};

// The surface of an open line buffered by `half_width_m`: round joins, and round caps (for
// junctions and dead ends) or butt ends. Empty for lines shorter than 1 mm.
Paths bufferLine(const std::vector<glm::dvec2>& line, double half_width_m, bool round_ends = true);

// A circle as a counter-clockwise polygon within kArcToleranceM of the true circle.
Paths disc(glm::dvec2 centre, double radius_m);
Paths polygonPaths(const Polygon& polygon);
// Union of `subject` restricted to `rect`, under the non-zero rule (orientation matters:
// outer rings counter-clockwise, holes clockwise).
Paths clipToRect(const Paths& subject, const Box& rect);

// The result of a final boolean operation both as nested polygons and as paths, so that
// polygons with holes need no extra union pass.
struct Region {
  std::vector<Polygon> polygons;
  Paths paths;
};
Region subtractRegion(const Paths& subject, const Paths& clip);
Region clipToRectRegion(const Paths& subject, const Box& rect);
// Signed area sum in m^2 (holes count negative), i.e. the covered area of a union result.
double area(const Paths& paths);
// Cuts the region into pieces inside grid squares of `cell_m` (aligned to multiples of
// cell_m) and returns the polygons of every piece.
std::vector<Polygon> toPolygonsInCells(const Paths& paths, double cell_m);

}  // namespace polis::clip
