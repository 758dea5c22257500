#include "engine/range_lod.hpp"

#include <meshoptimizer.h>

#include <algorithm>
#include <cassert>
#include <glm/geometric.hpp>

namespace polis {
namespace {

// A face counts as the bottom when it lies within this of the object's lowest point.
constexpr float kBottomSlackM = 0.01f;
// cos of the largest tilt of a face still taken for horizontal.
constexpr float kDownCos = 0.999f;

// One object's vertices compacted, positions welded: simplification sees a small connected
// surface instead of the piece's whole vertex buffer (meshoptimizer's tables are sized by the
// vertex count it is given).
struct Compact {
  std::vector<uint32_t> triangle;    // per welded triangle: its first index in the object
  std::vector<uint32_t> global;      // local vertex -> index into the piece's vertices
  std::vector<glm::vec3> positions;  // per local vertex
  std::vector<uint32_t> welded;      // the object's triangles over welded local vertices
  // Local vertices at each welded vertex's position: [member_first[w], member_first[w + 1]).
  std::vector<uint32_t> member_first, members;
};

bool compact(std::span<const MeshVertex> vertices, std::span<const uint32_t> indices,
             MeshLodLevel object, Compact& c) {
  std::vector<uint32_t> local;
  local.reserve(object.index_count);
  c.triangle.clear();
  for (uint32_t t = 0; t + 2 < object.index_count; t += 3) {
    const uint32_t* tri = &indices[object.first_index + t];
    if (tri[0] >= vertices.size() || tri[1] >= vertices.size() || tri[2] >= vertices.size())
      continue;  // the rasteriser skips such a triangle too
    local.insert(local.end(), tri, tri + 3);
    c.triangle.push_back(t);
  }
  if (local.empty()) return false;
  c.global = local;
  std::sort(c.global.begin(), c.global.end());
  c.global.erase(std::unique(c.global.begin(), c.global.end()), c.global.end());
  for (uint32_t& i : local)
    i = static_cast<uint32_t>(std::lower_bound(c.global.begin(), c.global.end(), i) -
                              c.global.begin());
  c.positions.resize(c.global.size());
  for (std::size_t v = 0; v < c.global.size(); ++v) c.positions[v] = vertices[c.global[v]].position;
  c.welded.resize(local.size());
  meshopt_generateShadowIndexBuffer(c.welded.data(), local.data(), local.size(), c.positions.data(),
                                    c.positions.size(), sizeof(glm::vec3), sizeof(glm::vec3));
  // Welded vertex of each local vertex (every local vertex is used by some triangle).
  std::vector<uint32_t> rep(c.global.size());
  for (std::size_t i = 0; i < local.size(); ++i) rep[local[i]] = c.welded[i];
  c.member_first.assign(c.global.size() + 1, 0);
  for (uint32_t r : rep) ++c.member_first[r + 1];
  for (std::size_t w = 1; w < c.member_first.size(); ++w)
    c.member_first[w] += c.member_first[w - 1];
  c.members.resize(c.global.size());
  std::vector<uint32_t> fill(c.member_first.begin(), c.member_first.end() - 1);
  for (uint32_t v = 0; v < rep.size(); ++v) c.members[fill[rep[v]]++] = v;
  return true;
}

// Per welded triangle whether levels after the first keep it: all but the downward
// horizontal faces in the object's bottom plane, unless that is all there is (a lone floor
// plate stays).
std::vector<bool> keptTriangles(const Compact& c, bool drop_bottom) {
  std::vector<bool> kept(c.welded.size() / 3, true);
  if (!drop_bottom) return kept;
  float z_lo = c.positions[0].z;
  for (const glm::vec3& p : c.positions) z_lo = std::min(z_lo, p.z);
  bool any = false;
  for (std::size_t t = 0; t < kept.size(); ++t) {
    const glm::vec3 a = c.positions[c.welded[3 * t]], b = c.positions[c.welded[3 * t + 1]],
                    d = c.positions[c.welded[3 * t + 2]];
    const glm::vec3 n = glm::cross(b - a, d - a);
    kept[t] =
        !(n.z < -kDownCos * glm::length(n) && std::max({a.z, b.z, d.z}) <= z_lo + kBottomSlackM);
    any = any || kept[t];
  }
  if (!any) kept.assign(kept.size(), true);
  return kept;
}

// Level 0 reordered in place: the triangles the next level keeps first, in their order, then
// the rest (bottom faces, triangles naming no vertex, a stray index) in theirs, so a level that
// only leaves out the floor is a prefix of level 0 and costs no indices. Draw order within a
// building changes nothing: its floor and roof never meet at equal depth.
uint32_t keptFirst(const Compact& c, const std::vector<bool>& kept, MeshLodLevel object,
                   std::span<uint32_t> out) {
  std::vector<uint32_t> reordered;
  reordered.reserve(object.index_count);
  std::vector<bool> moved(object.index_count, false);
  for (std::size_t t = 0; t < kept.size(); ++t) {
    if (!kept[t]) continue;
    const uint32_t* tri = &out[object.first_index + c.triangle[t]];
    reordered.insert(reordered.end(), tri, tri + 3);
    moved[c.triangle[t]] = moved[c.triangle[t] + 1] = moved[c.triangle[t] + 2] = true;
  }
  const auto prefix = static_cast<uint32_t>(reordered.size());
  for (uint32_t i = 0; i < object.index_count; ++i)
    if (!moved[i]) reordered.push_back(out[object.first_index + i]);
  std::copy(reordered.begin(), reordered.end(), out.begin() + object.first_index);
  return prefix;
}

// Back from welded to real vertices: each corner takes, of the vertices at its position, the
// one whose normal best matches the triangle's, so flat-shaded roof planes keep their own
// normals and colours (a gable keeps the wall colour) and smooth domes their smooth normals.
void appendResolved(std::span<const MeshVertex> vertices, const Compact& c,
                    std::span<const uint32_t> welded, std::vector<uint32_t>& out) {
  for (std::size_t t = 0; t + 2 < welded.size(); t += 3) {
    const glm::vec3 a = c.positions[welded[t]], b = c.positions[welded[t + 1]],
                    d = c.positions[welded[t + 2]];
    const glm::vec3 cross = glm::cross(b - a, d - a);
    const float length = glm::length(cross);
    const glm::vec3 n = length > 0 ? cross / length : glm::vec3(0, 0, 1);
    for (int k = 0; k < 3; ++k) {
      const uint32_t w = welded[t + k];
      uint32_t best = c.members[c.member_first[w]];
      float best_dot = -2;
      for (uint32_t m = c.member_first[w]; m < c.member_first[w + 1]; ++m) {
        const float dot = glm::dot(vertices[c.global[c.members[m]]].normal, n);
        if (dot > best_dot) best_dot = dot, best = c.members[m];
      }
      out.push_back(c.global[best]);
    }
  }
}

// Whether some vertex of the welded triangles lies inside the surface (each of its edges
// shared by two triangles): with the border locked only such vertices can move, so without one
// simplification has nothing to do. Flat and most ridge roofs have none; the check costs a
// fraction of a meshoptimizer call.
bool hasInteriorVertex(std::span<const uint32_t> welded, std::size_t vertex_count) {
  std::vector<uint64_t> edges;
  edges.reserve(welded.size());
  for (std::size_t t = 0; t + 2 < welded.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = welded[t + k], b = welded[t + (k + 1) % 3];
      edges.push_back(uint64_t(std::min(a, b)) << 32 | std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  std::vector<bool> border(vertex_count, false), used(vertex_count, false);
  for (std::size_t e = 0; e < edges.size();) {
    std::size_t n = 1;
    while (e + n < edges.size() && edges[e + n] == edges[e]) ++n;
    const auto a = static_cast<uint32_t>(edges[e] >> 32), b = static_cast<uint32_t>(edges[e]);
    used[a] = used[b] = true;
    if (n == 1) border[a] = border[b] = true;
    e += n;
  }
  for (std::size_t v = 0; v < vertex_count; ++v)
    if (used[v] && !border[v]) return true;
  return false;
}

}  // namespace

RangeLods buildRangeLods(std::span<const MeshVertex> vertices, std::span<const uint32_t> indices,
                         std::span<const MeshLodLevel> objects, uint32_t levels,
                         const RangeLodOptions& options) {
  assert(levels >= 1 && levels <= 3);
  RangeLods lods;
  lods.levels = std::clamp<uint32_t>(levels, 1, 3);
  lods.indices.assign(indices.begin(), indices.end());
  lods.ranges.reserve(objects.size() * lods.levels);
  Compact c;
  std::vector<uint32_t> simplified;
  for (const MeshLodLevel& object : objects) {
    assert(object.first_index + object.index_count <= indices.size());
    lods.ranges.push_back(object);
    if (lods.levels == 1) continue;
    if (!compact(vertices, indices, object, c)) {
      for (uint32_t l = 1; l < lods.levels; ++l) lods.ranges.push_back(object);
      continue;
    }
    glm::vec3 lo = c.positions[0], hi = c.positions[0];
    for (const glm::vec3& p : c.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    // meshoptimizer measures its error relative to the largest side of the bounding box.
    const glm::vec3 size = hi - lo;
    const float extent = std::max({size.x, size.y, size.z, 1e-6f});
    const std::vector<bool> kept = keptTriangles(c, options.drop_bottom_faces);
    const uint32_t prefix = keptFirst(c, kept, object, lods.indices);
    std::vector<uint32_t> previous;
    previous.reserve(prefix);
    for (std::size_t t = 0; t < kept.size(); ++t)
      if (kept[t]) previous.insert(previous.end(), &c.welded[3 * t], &c.welded[3 * t] + 3);
    // Unsimplified, level 1 is level 0 without its floor: a prefix of its range.
    MeshLodLevel last{object.first_index, prefix};
    std::size_t previous_count = prefix;
    const bool simplifiable = hasInteriorVertex(previous, c.positions.size());
    for (uint32_t l = 1; l < lods.levels; ++l) {
      if (!simplifiable) {
        lods.ranges.push_back(last);
        continue;
      }
      const float error =
          std::min(options.max_error_share[l - 1], options.max_error_m[l - 1] / extent);
      simplified.resize(previous.size());
      const std::size_t count = meshopt_simplify(
          simplified.data(), previous.data(), previous.size(), &c.positions[0].x,
          c.positions.size(), sizeof(glm::vec3), 0, error, meshopt_SimplifyLockBorder, nullptr);
      simplified.resize(count);
      if (count > 0) previous.swap(simplified);  // an object never vanishes
      if (previous.size() < previous_count) {
        const auto first = static_cast<uint32_t>(lods.indices.size());
        appendResolved(vertices, c, previous, lods.indices);
        last = {first, static_cast<uint32_t>(lods.indices.size()) - first};
        previous_count = previous.size();
      }
      lods.ranges.push_back(last);
    }
  }
  return lods;
}

}  // namespace polis
