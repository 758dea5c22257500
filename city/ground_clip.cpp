#include "city/ground_clip.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace polis::clip {
namespace {

using ClipperLib::cInt;
using ClipperLib::IntPoint;

Ring toRing(const Path& path) {
  Ring ring;
  ring.reserve(path.size());
  for (const auto& p : path) ring.push_back(toMetres(p));
  return ring;
}

// Outer nodes become polygons with their hole children; islands inside holes recurse.
void collect(const ClipperLib::PolyNode& node, std::vector<Polygon>& out) {
  for (const ClipperLib::PolyNode* child : node.Childs) {
    if (child->IsHole()) continue;
    Polygon polygon;
    polygon.outer = toRing(child->Contour);
    if (!ClipperLib::Orientation(child->Contour))
      std::reverse(polygon.outer.begin(), polygon.outer.end());
    for (const ClipperLib::PolyNode* hole : child->Childs) {
      Ring ring = toRing(hole->Contour);
      if (ClipperLib::Orientation(hole->Contour)) std::reverse(ring.begin(), ring.end());
      polygon.holes.push_back(std::move(ring));
      collect(*hole, out);
    }
    if (polygon.outer.size() >= 3) out.push_back(std::move(polygon));
  }
}

Path rectangle(cInt x0, cInt y0, cInt x1, cInt y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

Paths intersect(const Paths& subject, const Path& rect) {
  ClipperLib::Clipper clipper;
  clipper.AddPaths(subject, ClipperLib::ptSubject, true);
  clipper.AddPath(rect, ClipperLib::ptClip, true);
  Paths out;
  clipper.Execute(ClipperLib::ctIntersection, out, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  return out;
}

// Polygons with holes of a union result.
std::vector<Polygon> toPolygons(const Paths& paths) {
  ClipperLib::Clipper clipper;
  clipper.AddPaths(paths, ClipperLib::ptSubject, true);
  ClipperLib::PolyTree tree;
  clipper.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  std::vector<Polygon> out;
  collect(tree, out);
  return out;
}

// Recursive bisection along grid lines: each level touches every vertex once, so the cost is
// O(n log(extent / cell)) instead of one clip per cell.
void splitCells(const Paths& paths, cInt cell, std::vector<Polygon>& out) {
  if (paths.empty()) return;
  Box box;
  box.add(paths);
  auto cellOf = [cell](cInt v) {
    return static_cast<cInt>(std::floor(static_cast<double>(v) / static_cast<double>(cell)));
  };
  const cInt cx0 = cellOf(box.min_x), cx1 = cellOf(box.max_x - 1);
  const cInt cy0 = cellOf(box.min_y), cy1 = cellOf(box.max_y - 1);
  if (cx0 >= cx1 && cy0 >= cy1) {
    const auto polygons = toPolygons(paths);
    out.insert(out.end(), polygons.begin(), polygons.end());
    return;
  }
  const cInt pad = cell;  // keeps the clip rectangles strictly outside the data on three sides
  if (cx1 - cx0 >= cy1 - cy0) {
    const cInt cut = ((cx0 + cx1 + 1) / 2) * cell;
    splitCells(intersect(paths, rectangle(box.min_x - pad, box.min_y - pad, cut, box.max_y + pad)),
               cell, out);
    splitCells(intersect(paths, rectangle(cut, box.min_y - pad, box.max_x + pad, box.max_y + pad)),
               cell, out);
  } else {
    const cInt cut = ((cy0 + cy1 + 1) / 2) * cell;
    splitCells(intersect(paths, rectangle(box.min_x - pad, box.min_y - pad, box.max_x + pad, cut)),
               cell, out);
    splitCells(intersect(paths, rectangle(box.min_x - pad, cut, box.max_x + pad, box.max_y + pad)),
               cell, out);
  }
}

}  // namespace

IntPoint toInt(glm::dvec2 p) {
  return {static_cast<cInt>(std::llround(p.x * kScale)),
          static_cast<cInt>(std::llround(p.y * kScale))};
}

glm::dvec2 toMetres(const IntPoint& p) {
  return {static_cast<double>(p.X) / kScale, static_cast<double>(p.Y) / kScale};
}

void Box::add(const Paths& paths) {
  for (const auto& path : paths) {
    for (const auto& p : path) {
      min_x = std::min(min_x, p.X);
      min_y = std::min(min_y, p.Y);
      max_x = std::max(max_x, p.X);
      max_y = std::max(max_y, p.Y);
    }
  }
}

void Box::add(const Box& other) {
  min_x = std::min(min_x, other.min_x);
  min_y = std::min(min_y, other.min_y);
  max_x = std::max(max_x, other.max_x);
  max_y = std::max(max_y, other.max_y);
}

Paths bufferLine(const std::vector<glm::dvec2>& line, double half_width_m, bool round_ends) {
  Path path;
  path.reserve(line.size());
  for (const auto& p : line) {
    const IntPoint q = toInt(p);
    if (path.empty() || path.back() != q) path.push_back(q);
  }
  Paths out;
  if (path.size() < 2 || !(half_width_m > 0)) return out;
  ClipperLib::ClipperOffset offset(2.0, kArcToleranceM * kScale);
  offset.AddPath(path, ClipperLib::jtRound,
                 round_ends ? ClipperLib::etOpenRound : ClipperLib::etOpenButt);
  offset.Execute(out, half_width_m * kScale);
  return out;
}

Paths clipToRect(const Paths& subject, const Box& rect) {
  return intersect(subject, rectangle(rect.min_x, rect.min_y, rect.max_x, rect.max_y));
}

namespace {

Region regionOf(ClipperLib::Clipper& clipper, ClipperLib::ClipType type) {
  ClipperLib::PolyTree tree;
  clipper.Execute(type, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  Region region;
  collect(tree, region.polygons);
  ClipperLib::PolyTreeToPaths(tree, region.paths);
  return region;
}

}  // namespace

Region subtractRegion(const Paths& subject, const Paths& clip) {
  ClipperLib::Clipper clipper;
  clipper.AddPaths(subject, ClipperLib::ptSubject, true);
  clipper.AddPaths(clip, ClipperLib::ptClip, true);
  return regionOf(clipper, clip.empty() ? ClipperLib::ctUnion : ClipperLib::ctDifference);
}

Region clipToRectRegion(const Paths& subject, const Box& rect) {
  ClipperLib::Clipper clipper;
  clipper.AddPaths(subject, ClipperLib::ptSubject, true);
  clipper.AddPath(rectangle(rect.min_x, rect.min_y, rect.max_x, rect.max_y), ClipperLib::ptClip,
                  true);
  return regionOf(clipper, ClipperLib::ctIntersection);
}

Paths disc(glm::dvec2 centre, double radius_m) {
  if (!(radius_m > 0)) return {};
  const double step = 2.0 * std::acos(std::max(-1.0, 1.0 - kArcToleranceM / radius_m));
  const int n = std::max(8, static_cast<int>(std::ceil(2.0 * 3.14159265358979 / step)));
  Path path;
  path.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * 3.14159265358979 * i / n;
    path.push_back(toInt(centre + radius_m * glm::dvec2(std::cos(a), std::sin(a))));
  }
  return {path};
}

Paths polygonPaths(const Polygon& polygon) {
  Paths paths;
  auto add = [&](const Ring& ring, bool outer) {
    Path path;
    path.reserve(ring.size());
    for (const auto& p : ring) path.push_back(toInt(p));
    // Clipper's non-zero union needs outer rings positive and holes negative.
    if (ClipperLib::Orientation(path) != outer) ClipperLib::ReversePath(path);
    paths.push_back(std::move(path));
  };
  add(polygon.outer, true);
  for (const auto& hole : polygon.holes) add(hole, false);
  return paths;
}

double area(const Paths& paths) {
  double sum = 0;
  for (const auto& path : paths) sum += ClipperLib::Area(path);
  return sum / (kScale * kScale);
}

std::vector<Polygon> toPolygonsInCells(const Paths& paths, double cell_m) {
  std::vector<Polygon> out;
  splitCells(paths, std::max<cInt>(static_cast<cInt>(cell_m * kScale), 1000), out);
  return out;
}

}  // namespace polis::clip
