#include "city/slice_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <unordered_map>

namespace polis {
namespace {

// Field values this close to the level count as on it, so vertices already on a kink line
// (a ridge through an outline vertex) spawn no sliver triangles. Both fields in use (distance
// to a line, skeleton time) change by at most 1 m per metre, so the tolerance is also the
// least distance between a new vertex and the ends of the edge it splits.
//
// Line cuts (ridge-axis roofs) take heights from each vertex's true position, so a vertex
// counted as on a line stays on the roof surface: 1 cm keeps cuts near an outline corner
// from landing within float32 noise of each other. Time cuts (skeleton roofs) clamp heights
// by level, so there a vertex must really be on the level: a tenth of a millimetre.
constexpr double kOnLine = 1e-2;
constexpr double kOnTime = 1e-4;

int8_t sideOf(double s, double tolerance) {
  return std::abs(s) <= tolerance ? 0 : (s > 0 ? 1 : -1);
}

}  // namespace

SliceMesh::SliceMesh(const Triangulation& triangulation, const Polygon& polygon) {
  std::vector<const Ring*> rings{&polygon.outer};
  for (const Ring& hole : polygon.holes) rings.push_back(&hole);
  uint32_t first = 0;
  for (const Ring* ring : rings) {
    const auto n = static_cast<uint32_t>(ring->size());
    for (uint32_t i = 0; i < n; ++i) {
      m_ring_next.push_back(first + (i + 1) % n);
      m_ring_prev.push_back(first + (i + n - 1) % n);
    }
    first += n;
  }
  for (std::size_t i = 0; i < triangulation.points.size(); ++i) {
    const int32_t source = triangulation.source[i];
    addVertex(triangulation.points[i], 0,
              source >= 0 && static_cast<uint32_t>(source) < first ? source : -1);
  }
  for (const auto& t : triangulation.triangles) addTriangle(t[0], t[1], t[2]);
}

uint32_t SliceMesh::addVertex(glm::dvec2 p, double t, int32_t ring_vertex) {
  points.push_back(p);
  time.push_back(t);
  m_ring_vertex.push_back(ring_vertex);
  m_ring_edge.push_back(-1);
  return static_cast<uint32_t>(points.size() - 1);
}

void SliceMesh::addTriangle(uint32_t a, uint32_t b, uint32_t c, int32_t tag) {
  triangles.push_back({a, b, c});
  tags.push_back(tag);
}

void SliceMesh::sliceByLine(glm::dvec2 normal, double offset) {
  std::vector<double> field(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) field[i] = glm::dot(normal, points[i]);
  slice(field, offset, false);
}

void SliceMesh::sliceByTime(double level) { slice(time, level, true); }

int32_t SliceMesh::commonOutlineEdge(uint32_t a, uint32_t b) const {
  auto edgesOf = [&](uint32_t v, int32_t out[2]) {
    out[0] = out[1] = -1;
    if (m_ring_edge[v] >= 0) {
      out[0] = m_ring_edge[v];
    } else if (m_ring_vertex[v] >= 0) {
      out[0] = m_ring_vertex[v];  // the edge it starts
      out[1] = static_cast<int32_t>(m_ring_prev[static_cast<uint32_t>(m_ring_vertex[v])]);
    }
  };
  int32_t ea[2], eb[2];
  edgesOf(a, ea);
  edgesOf(b, eb);
  for (int32_t x : ea) {
    if (x < 0) continue;
    for (int32_t y : eb) {
      if (x == y) return x;
    }
  }
  return -1;
}

void SliceMesh::slice(const std::vector<double>& field, double level, bool exact_time) {
  std::vector<double> value(field.begin(), field.end());
  std::vector<int8_t> side(points.size());
  const double tolerance = exact_time ? kOnTime : kOnLine;
  for (std::size_t i = 0; i < points.size(); ++i) side[i] = sideOf(value[i] - level, tolerance);

  std::unordered_map<uint64_t, uint32_t> splits;
  auto split = [&](uint32_t a, uint32_t b) {
    const uint32_t lo = std::min(a, b);
    const uint32_t hi = std::max(a, b);
    const uint64_t key = (static_cast<uint64_t>(lo) << 32) | hi;
    if (auto it = splits.find(key); it != splits.end()) return it->second;
    const double fa = value[lo] - level;
    const double fb = value[hi] - level;
    const double t = fa / (fa - fb);
    const glm::dvec2 p = points[lo] + (points[hi] - points[lo]) * t;
    const double tm = exact_time ? level : time[lo] + (time[hi] - time[lo]) * t;
    const int32_t edge = commonOutlineEdge(lo, hi);
    const uint32_t v = addVertex(p, tm);
    m_ring_edge[v] = edge;
    side.push_back(0);
    value.push_back(level);
    splits.emplace(key, v);
    return v;
  };

  std::vector<std::array<uint32_t, 3>> out;
  std::vector<int32_t> out_tags;
  out.reserve(triangles.size() * 2);
  out_tags.reserve(triangles.size() * 2);
  auto emit = [&](uint32_t a, uint32_t b, uint32_t c, int32_t tag) {
    out.push_back({a, b, c});
    out_tags.push_back(tag);
  };
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto tri = triangles[t];
    const int32_t tag = tags[t];
    const int8_t s[3] = {side[tri[0]], side[tri[1]], side[tri[2]]};
    const int pos = (s[0] > 0) + (s[1] > 0) + (s[2] > 0);
    const int neg = (s[0] < 0) + (s[1] < 0) + (s[2] < 0);
    if (pos == 0 || neg == 0) {
      emit(tri[0], tri[1], tri[2], tag);
      continue;
    }
    if (pos + neg == 2) {
      // One vertex on the line: rotate it first, split the opposite edge.
      int k = s[0] == 0 ? 0 : (s[1] == 0 ? 1 : 2);
      const uint32_t z = tri[k], p1 = tri[(k + 1) % 3], p2 = tri[(k + 2) % 3];
      const uint32_t m = split(p1, p2);
      emit(z, p1, m, tag);
      emit(z, m, p2, tag);
      continue;
    }
    // No vertex on the line: the lone vertex goes first; a triangle and a quad remain.
    int k = (s[0] != s[1] && s[0] != s[2]) ? 0 : (s[1] != s[0] && s[1] != s[2]) ? 1 : 2;
    const uint32_t a = tri[k], b = tri[(k + 1) % 3], c = tri[(k + 2) % 3];
    const uint32_t mab = split(a, b);
    const uint32_t mac = split(a, c);
    emit(a, mab, mac, tag);
    emit(mab, b, c, tag);
    emit(mab, c, mac, tag);
  }
  triangles = std::move(out);
  tags = std::move(out_tags);
}

std::vector<std::vector<uint32_t>> SliceMesh::outlineChains() const {
  const std::size_t inputs = m_ring_next.size();
  std::vector<int64_t> mesh_of(inputs, -1);
  std::vector<std::vector<uint32_t>> interior(inputs);
  for (uint32_t v = 0; v < points.size(); ++v) {
    if (m_ring_vertex[v] >= 0 && mesh_of[static_cast<std::size_t>(m_ring_vertex[v])] < 0) {
      mesh_of[static_cast<std::size_t>(m_ring_vertex[v])] = v;
    }
    if (m_ring_edge[v] >= 0) interior[static_cast<std::size_t>(m_ring_edge[v])].push_back(v);
  }
  std::vector<std::vector<uint32_t>> chains(inputs);
  for (std::size_t e = 0; e < inputs; ++e) {
    const int64_t a = mesh_of[e];
    const int64_t b = mesh_of[m_ring_next[e]];
    if (a < 0 || b < 0 || a == b) continue;
    const glm::dvec2 pa = points[static_cast<std::size_t>(a)];
    const glm::dvec2 dir = points[static_cast<std::size_t>(b)] - pa;
    auto& mid = interior[e];
    std::sort(mid.begin(), mid.end(), [&](uint32_t x, uint32_t y) {
      return glm::dot(points[x] - pa, dir) < glm::dot(points[y] - pa, dir);
    });
    auto& chain = chains[e];
    chain.push_back(static_cast<uint32_t>(a));
    chain.insert(chain.end(), mid.begin(), mid.end());
    chain.push_back(static_cast<uint32_t>(b));
  }
  return chains;
}

}  // namespace polis
