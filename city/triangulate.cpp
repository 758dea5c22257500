#include "city/triangulate.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <deque>
#include <exception>
#include <limits>

namespace polis {
namespace {

struct VertexInfo {
  int32_t source = -1;
  uint32_t output = std::numeric_limits<uint32_t>::max();
};
struct FaceInfo {
  int nesting = -1;  // 0 outside, 1 inside the outer ring, 2 inside a hole, ...
};

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, Kernel>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Exact_predicates_tag: crossing constraints (bad input that slipped through) are split at
// their intersection instead of throwing.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;
using FaceHandle = Cdt::Face_handle;

// Flood fill from the infinite face; crossing a constrained edge increments the nesting
// level, so odd levels are inside the polygon whatever the ring orientations.
void markDomains(Cdt& cdt) {
  std::deque<std::pair<FaceHandle, int>> seeds{{cdt.infinite_face(), 0}};
  std::deque<FaceHandle> queue;
  while (!seeds.empty()) {
    auto [seed, level] = seeds.front();
    seeds.pop_front();
    if (seed->info().nesting != -1) continue;
    queue.push_back(seed);
    while (!queue.empty()) {
      FaceHandle f = queue.front();
      queue.pop_front();
      if (f->info().nesting != -1) continue;
      f->info().nesting = level;
      for (int i = 0; i < 3; ++i) {
        FaceHandle n = f->neighbor(i);
        if (n->info().nesting != -1) continue;
        if (cdt.is_constrained(Cdt::Edge(f, i))) {
          seeds.emplace_back(n, level + 1);
        } else {
          queue.push_back(n);
        }
      }
    }
  }
}

void insertRing(Cdt& cdt, const Ring& ring, int32_t first_source) {
  if (ring.size() < 2) return;
  std::vector<Cdt::Vertex_handle> handles;
  handles.reserve(ring.size());
  for (std::size_t i = 0; i < ring.size(); ++i) {
    Cdt::Vertex_handle v = cdt.insert(Kernel::Point_2(ring[i].x, ring[i].y));
    // A duplicate point returns the existing vertex: keep its first source.
    if (v->info().source < 0) v->info().source = first_source + static_cast<int32_t>(i);
    handles.push_back(v);
  }
  for (std::size_t i = 0; i < handles.size(); ++i) {
    auto a = handles[i];
    auto b = handles[(i + 1) % handles.size()];
    if (a != b) cdt.insert_constraint(a, b);
  }
}

bool extract(Cdt& cdt, Triangulation& out) {
  out.points.clear();
  out.source.clear();
  out.triangles.clear();
  if (cdt.dimension() < 2) return false;  // all points collinear: no faces to mark
  markDomains(cdt);
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().nesting % 2 != 1) continue;
    std::array<uint32_t, 3> tri{};
    for (int i = 0; i < 3; ++i) {
      auto v = f->vertex(i);
      if (v->info().output == std::numeric_limits<uint32_t>::max()) {
        v->info().output = static_cast<uint32_t>(out.points.size());
        out.points.emplace_back(v->point().x(), v->point().y());
        out.source.push_back(v->info().source);
      }
      tri[i] = v->info().output;
    }
    out.triangles.push_back(tri);  // CGAL faces are counter-clockwise
  }
  return !out.triangles.empty();
}

}  // namespace

bool triangulatePolygon(const Polygon& polygon, Triangulation& out) {
  try {
    Cdt cdt;
    insertRing(cdt, polygon.outer, 0);
    auto next = static_cast<int32_t>(polygon.outer.size());
    for (const Ring& hole : polygon.holes) {
      insertRing(cdt, hole, next);
      next += static_cast<int32_t>(hole.size());
    }
    return extract(cdt, out);
  } catch (const std::exception&) {
    return false;  // CGAL precondition or numeric failure: caller falls back or skips
  }
}

bool triangulateRing(const Ring& ring, Triangulation& out) {
  try {
    Cdt cdt;
    insertRing(cdt, ring, 0);
    return extract(cdt, out);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace polis
