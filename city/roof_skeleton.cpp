// Straight-skeleton roofs: hipped, mansard, and the skeleton variants of pyramidal, dome, onion
// and cone for footprints the radial builder cannot handle.
//
// Each skeleton face belongs to one outline edge and rises from it at constant slope, so a
// node's height is proportional to its skeleton time. The faces are triangulated into one mesh
// sharing the skeleton's nodes; profiles with kinks (mansard, dome) cut that mesh along level
// sets of time, so every triangle stays planar and no T-junctions appear.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/create_straight_skeleton_2.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <map>
#include <unordered_map>

#include "city/roof_geometry.hpp"
#include "city/slice_mesh.hpp"
#include "city/triangulate.hpp"

namespace polis::roof {
namespace {

// The skeleton is O(n^2 log n); beyond this an outline (a huge multipolygon) is drawn flat.
constexpr std::size_t kMaxSkeletonVertices = 3000;
constexpr int kDomeLevels = 6;
// Interior nodes closer than this are one node: simultaneous events (the apex of a square)
// come out as several nodes at the same point. Anything coarser moves nodes enough to fold
// faces over; near-degenerate skeletons are caught by the checks and rebuilt exactly.
constexpr double kMergeM = 1e-7;
// sin of the widest angle still treated as a fold-back spike in a skeleton face.
constexpr double kSpikeSin = 1e-6;
// Mansard lower faces rise at about 70 degrees: horizontal inset = height / tan(70 deg).
constexpr double kMansardInsetPerHeight = 0.364;
constexpr int32_t kTagFlatTop = -1;

double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

struct Node {
  glm::dvec2 p;
  double t;
  bool contour;
};

double area2(const Ring& ring) {
  double sum = 0;
  for (std::size_t k = 0; k < ring.size(); ++k) sum += cross(ring[k], ring[(k + 1) % ring.size()]);
  return sum;
}

// The triangulated faces must form one consistently oriented sheet whose only border is the
// outline; anything else (a face folded by a near-degenerate event) would leave a crack, so
// the caller draws a flat roof instead.
void checkClosedSheet(const SliceMesh& mesh, const std::vector<bool>& on_outline,
                      std::size_t outline_edges) {
  std::unordered_map<uint64_t, int> directed;
  auto key = [](uint32_t a, uint32_t b) { return (static_cast<uint64_t>(a) << 32) | b; };
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      if (++directed[key(t[k], t[(k + 1) % 3])] > 1) throw RoofError("skeleton faces overlap");
    }
  }
  std::size_t border = 0;
  for (const auto& [edge, count] : directed) {
    const auto a = static_cast<uint32_t>(edge >> 32);
    const auto b = static_cast<uint32_t>(edge & 0xffffffffu);
    if (directed.count(key(b, a))) continue;
    if (!on_outline[a] || !on_outline[b]) throw RoofError("skeleton faces leave a gap");
    ++border;
  }
  if (border != outline_edges) throw RoofError("skeleton faces do not follow the outline");
}

// Piecewise-linear profile over normalised time u in [0, 1] -> height fraction in [0, 1].
struct Profile {
  std::vector<double> u;
  std::vector<double> z;
  double at(double x) const {
    if (x <= u.front()) return z.front();
    for (std::size_t k = 1; k < u.size(); ++k) {
      if (x <= u[k]) return z[k - 1] + (z[k] - z[k - 1]) * (x - u[k - 1]) / (u[k] - u[k - 1]);
    }
    return z.back();
  }
};

Profile profileFor(RoofShape shape, double t_max, double height) {
  switch (shape) {
    case RoofShape::Mansard: {
      double inset = kMansardInsetPerHeight * height;
      // Narrow footprints: keep a flat top of at least a fifth of the half-width.
      if (inset > 0.8 * t_max) inset = 0.6 * t_max;
      return {{0, inset / t_max, 1}, {0, 1, 1}};
    }
    case RoofShape::Dome:
    case RoofShape::Onion: {
      // Quarter ellipse: seen from each outline edge the roof rises like a dome.
      Profile p;
      for (int k = 0; k <= kDomeLevels; ++k) {
        const double phi = (3.14159265358979323846 / 2) * k / kDomeLevels;
        p.u.push_back(1 - std::cos(phi));
        p.z.push_back(std::sin(phi));
      }
      p.u.back() = 1;
      p.z.back() = 1;
      return p;
    }
    default:
      return {{0, 1}, {0, 1}};  // hipped, pyramidal, cone: one slope per face
  }
}

template <class K>
std::vector<typename K::Point_2> toPoints(const Ring& ring) {
  std::vector<typename K::Point_2> points;
  points.reserve(ring.size());
  for (const auto& p : ring) points.emplace_back(p.x, p.y);
  return points;
}

bool isConvex(const Ring& ring) {
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec2 a = ring[i], b = ring[(i + 1) % n], c = ring[(i + 2) % n];
    if (cross(b - a, c - b) < -1e-12 * glm::dot(b - a, b - a)) return false;
  }
  return true;
}

// Triangulates one skeleton face (ids index the shared mesh vertices) into `mesh`.
// True when the outline turns back on itself at b (a zero-width spike a -> b -> c).
bool foldsBack(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  const glm::dvec2 u = b - a, v = c - b;
  return glm::dot(u, v) < 0 && std::abs(cross(u, v)) <= kSpikeSin * glm::length(u) * glm::length(v);
}

void addFace(std::vector<uint32_t> ids, SliceMesh& mesh, int32_t tag) {
  // Near-simultaneous events can leave a face with a zero-width spike (a node lying on a
  // bisector it is not split from). Cut each spike off as a zero-area triangle: its edges
  // still pair with the neighbouring faces, and what remains is a simple polygon.
  for (std::size_t k = 0; ids.size() > 3 && k < ids.size();) {
    const std::size_t n = ids.size();
    const uint32_t a = ids[(k + n - 1) % n], b = ids[k], c = ids[(k + 1) % n];
    if (foldsBack(mesh.points[a], mesh.points[b], mesh.points[c])) {
      mesh.addTriangle(a, b, c, tag);
      ids.erase(ids.begin() + static_cast<std::ptrdiff_t>(k));
      k = 0;
    } else {
      ++k;
    }
  }
  Ring ring;
  ring.reserve(ids.size());
  for (uint32_t id : ids) ring.push_back(mesh.points[id]);
  if (isConvex(ring)) {
    for (std::size_t k = 1; k + 1 < ids.size(); ++k)
      mesh.addTriangle(ids[0], ids[k], ids[k + 1], tag);
    return;
  }
  // Skeleton faces are monotone but not convex in general: let the CDT handle them.
  Triangulation tri;
  if (!triangulateRing(ring, tri)) throw RoofError("could not triangulate a skeleton face");
  double covered = 0;
  for (const auto& t : tri.triangles) {
    covered += cross(tri.points[t[1]] - tri.points[t[0]], tri.points[t[2]] - tri.points[t[0]]);
  }
  const double expected = area2(ring);
  if (std::abs(covered - expected) > 1e-6 * std::abs(expected) + 1e-9) {
    throw RoofError("skeleton face folds over itself");
  }
  for (const auto& t : tri.triangles) {
    const int32_t a = tri.source[t[0]], b = tri.source[t[1]], c = tri.source[t[2]];
    if (a < 0 || b < 0 || c < 0) throw RoofError("skeleton face intersects itself");
    mesh.addTriangle(ids[static_cast<std::size_t>(a)], ids[static_cast<std::size_t>(b)],
                     ids[static_cast<std::size_t>(c)], tag);
  }
}

struct SkeletonMesh {
  SliceMesh mesh;
  double t_max = 0;
};

// Skeleton faces of `polygon` as one triangle mesh over the skeleton nodes (time per vertex,
// tag = face index). Throws RoofError when the skeleton is unusable.
template <class K>
SkeletonMesh skeletonMesh(const Polygon& polygon, std::size_t outline_edges) {
  const auto outer = toPoints<K>(polygon.outer);
  std::vector<std::vector<typename K::Point_2>> holes;
  for (const Ring& hole : polygon.holes) holes.push_back(toPoints<K>(hole));
  const auto skeleton = CGAL::create_interior_straight_skeleton_2(outer.begin(), outer.end(),
                                                                  holes.begin(), holes.end(), K());
  if (!skeleton) throw RoofError("straight skeleton construction failed");

  // Shared mesh vertices: skeleton nodes, interior nodes at one point merged. Outline nodes
  // never move: the walls below end exactly there.
  SkeletonMesh result;
  SliceMesh& mesh = result.mesh;
  double& t_max = result.t_max;
  std::vector<Node> nodes;
  std::unordered_map<int, std::size_t> node_of_id;
  for (auto v = skeleton->vertices_begin(); v != skeleton->vertices_end(); ++v) {
    if (v->has_infinite_time()) throw RoofError("skeleton node at infinity");
    const glm::dvec2 p(CGAL::to_double(v->point().x()), CGAL::to_double(v->point().y()));
    const double t = v->is_contour() ? 0.0 : CGAL::to_double(v->time());
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(t)) {
      throw RoofError("non-finite skeleton node");
    }
    node_of_id[v->id()] = nodes.size();
    nodes.push_back({p, t, v->is_contour()});
    t_max = std::max(t_max, t);
  }
  if (!(t_max > 1e-6)) throw RoofError("degenerate straight skeleton");
  std::vector<std::size_t> parent(nodes.size());
  for (std::size_t k = 0; k < parent.size(); ++k) parent[k] = k;
  auto find = [&](std::size_t k) {
    while (parent[k] != k) k = parent[k] = parent[parent[k]];
    return k;
  };
  auto unite = [&](std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the first node represents
  };
  std::map<std::pair<int64_t, int64_t>, std::vector<std::size_t>> cells;
  auto cellOf = [](glm::dvec2 p) {
    return std::make_pair(static_cast<int64_t>(std::floor(p.x / kMergeM)),
                          static_cast<int64_t>(std::floor(p.y / kMergeM)));
  };
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    if (nodes[k].contour) continue;
    const auto [cx, cy] = cellOf(nodes[k].p);
    for (int64_t dx = -1; dx <= 1; ++dx) {
      for (int64_t dy = -1; dy <= 1; ++dy) {
        auto it = cells.find({cx + dx, cy + dy});
        if (it == cells.end()) continue;
        for (std::size_t other : it->second) {
          if (glm::length(nodes[other].p - nodes[k].p) <= kMergeM) unite(other, k);
        }
      }
    }
    cells[{cx, cy}].push_back(k);
  }
  std::vector<bool> on_outline;
  std::vector<uint32_t> vertex_of_node(nodes.size(), UINT32_MAX);
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const std::size_t root = find(k);
    if (vertex_of_node[root] == UINT32_MAX) {
      vertex_of_node[root] = mesh.addVertex(nodes[root].p, nodes[root].t);
      on_outline.push_back(nodes[root].contour);
    }
    vertex_of_node[k] = vertex_of_node[root];
  }
  std::unordered_map<int, uint32_t> vertex_of_id;
  for (const auto& [id, k] : node_of_id) vertex_of_id[id] = vertex_of_node[k];

  int32_t face_index = 0;
  for (auto f = skeleton->faces_begin(); f != skeleton->faces_end(); ++f, ++face_index) {
    std::vector<uint32_t> ids;
    auto h = f->halfedge();
    const auto start = h;
    do {
      const uint32_t id = vertex_of_id.at(h->vertex()->id());
      if (ids.empty() || ids.back() != id) ids.push_back(id);
      h = h->next();
    } while (h != start);
    while (ids.size() > 1 && ids.front() == ids.back()) ids.pop_back();
    if (ids.size() < 3) continue;  // collapsed face between coincident nodes
    Ring ring;
    for (uint32_t id : ids) ring.push_back(mesh.points[id]);
    if (area2(ring) < 0) std::reverse(ids.begin(), ids.end());
    addFace(ids, mesh, face_index);
  }
  if (mesh.triangles.empty()) throw RoofError("straight skeleton has no faces");
  checkClosedSheet(mesh, on_outline, outline_edges);
  return result;
}

}  // namespace

void buildSkeletonRoof(const RoofInput& input, std::vector<Surface>& out) {
  const Polygon& polygon = *input.polygon;
  std::size_t vertices = polygon.outer.size();
  for (const Ring& hole : polygon.holes) vertices += hole.size();
  if (vertices > kMaxSkeletonVertices) throw RoofError("outline too large for a skeleton roof");

  SkeletonMesh skeleton;
  try {
    skeleton = skeletonMesh<CGAL::Exact_predicates_inexact_constructions_kernel>(polygon, vertices);
  } catch (const std::exception&) {
    // Inexact constructions can place nearly simultaneous events inconsistently (a face that
    // folds over itself). Exact constructions are much slower, so only those rare outlines
    // pay for them.
    skeleton = skeletonMesh<CGAL::Exact_predicates_exact_constructions_kernel>(polygon, vertices);
  }
  SliceMesh& mesh = skeleton.mesh;
  const double t_max = skeleton.t_max;

  const double height = input.roof_top_m - input.wall_top_m;
  const Profile profile = profileFor(input.shape, t_max, height);
  for (std::size_t k = 1; k + 1 < profile.u.size(); ++k) mesh.sliceByTime(profile.u[k] * t_max);

  std::vector<double> z(mesh.points.size());
  for (std::size_t v = 0; v < z.size(); ++v) {
    z[v] = input.wall_top_m + height * profile.at(mesh.time[v] / t_max);
  }
  const bool curved = input.shape == RoofShape::Dome || input.shape == RoofShape::Onion;
  if (curved) {
    std::fill(mesh.tags.begin(), mesh.tags.end(), 0);  // one smooth surface
  } else if (input.shape == RoofShape::Mansard) {
    // Triangles above the kink form the flat top: one surface, shared vertices.
    const double kink = profile.u[1] * t_max;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const auto& tri = mesh.triangles[t];
      const double tc = (mesh.time[tri[0]] + mesh.time[tri[1]] + mesh.time[tri[2]]) / 3.0;
      if (tc > kink) mesh.tags[t] = kTagFlatTop;
    }
  }
  appendTaggedSurfaces(mesh, z, curved, out);
}

}  // namespace polis::roof
