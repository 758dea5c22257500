#pragma once
// Shared checks for generated building meshes: closed, consistently oriented, finite.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <map>
#include <tuple>
#include <vector>

#include "city/city_mesh.hpp"
#include "city/wall_quads.hpp"

namespace polis::test {

struct MeshReport {
  std::size_t triangles = 0;
  std::size_t open_edges = 0;  // directed edges without exactly one opposite partner
  std::size_t inverted = 0;    // triangles whose winding disagrees with the vertex normal
  std::size_t non_finite = 0;
  double volume = 0;  // signed, m^3: positive for outward-facing solids
  float min_z = INFINITY;
  float max_z = -INFINITY;
};

// Welds positions within 10 micrometres, drops triangles that collapse, then requires every
// directed edge (a, b) to appear once and (b, a) once: a closed, consistently oriented
// 2-manifold. The builder emits shared corners from the same doubles, so copies agree to the
// last bit in x and y and to rounding noise in z; a 1 mm weld would also fuse vertices that
// are legitimately that close (roof cuts beside a sharp corner) and report false seams.
// Walls are FacadeFrames: checkSolid() and checkMesh(mesh) add them as triangles first.
inline MeshReport checkTriangles(const CityMesh& mesh, uint32_t first_index, uint32_t index_count) {
  MeshReport r;
  constexpr double kWeldM = 1e-5;
  std::map<std::tuple<int64_t, int64_t, int64_t>, std::vector<uint32_t>> cells;
  std::vector<glm::dvec3> welded;
  std::map<uint32_t, uint32_t> weld_of;
  auto weld = [&](uint32_t v) {
    if (auto it = weld_of.find(v); it != weld_of.end()) return it->second;
    const glm::dvec3 p(mesh.vertices[v].position);
    const auto cx = static_cast<int64_t>(std::floor(p.x / kWeldM));
    const auto cy = static_cast<int64_t>(std::floor(p.y / kWeldM));
    const auto cz = static_cast<int64_t>(std::floor(p.z / kWeldM));
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dy = -1; dy <= 1; ++dy)
        for (int64_t dz = -1; dz <= 1; ++dz) {
          auto it = cells.find({cx + dx, cy + dy, cz + dz});
          if (it == cells.end()) continue;
          for (uint32_t w : it->second) {
            if (glm::length(welded[w] - p) <= kWeldM) return weld_of[v] = w;
          }
        }
    const auto w = static_cast<uint32_t>(welded.size());
    welded.push_back(p);
    cells[{cx, cy, cz}].push_back(w);
    return weld_of[v] = w;
  };
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  glm::dvec3 ref(0);
  if (index_count > 0) ref = glm::dvec3(mesh.vertices[mesh.indices[first_index]].position);
  for (uint32_t i = first_index; i + 3 <= first_index + index_count; i += 3) {
    const uint32_t v[3] = {mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]};
    ++r.triangles;
    for (uint32_t k : v) {
      const CityVertex& cv = mesh.vertices[k];
      const glm::dvec3 p(cv.position), n(cv.normal);
      if (!std::isfinite(p.x + p.y + p.z + n.x + n.y + n.z)) ++r.non_finite;
      r.min_z = std::min(r.min_z, cv.position.z);
      r.max_z = std::max(r.max_z, cv.position.z);
    }
    const glm::dvec3 a = glm::dvec3(mesh.vertices[v[0]].position) - ref;
    const glm::dvec3 b = glm::dvec3(mesh.vertices[v[1]].position) - ref;
    const glm::dvec3 c = glm::dvec3(mesh.vertices[v[2]].position) - ref;
    r.volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    const glm::dvec3 face = glm::cross(b - a, c - a);
    const double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
    // Slivers thinner than 1 mm have no reliable winding once stored as float32 kilometres
    // from the origin; they are invisible and the edge test still covers them.
    if (longest > 0 && glm::length(face) / longest > 1e-3) {
      for (uint32_t k : v) {
        if (glm::dot(face, glm::dvec3(mesh.vertices[k].normal)) <= 0) {
          ++r.inverted;
          break;
        }
      }
    }
    const uint32_t w[3] = {weld(v[0]), weld(v[1]), weld(v[2])};
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) continue;
    for (int e = 0; e < 3; ++e) ++directed[{w[e], w[(e + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    auto opposite = directed.find({edge.second, edge.first});
    if (count != 1 || opposite == directed.end() || opposite->second != 1) ++r.open_edges;
  }
  return r;
}

inline MeshReport checkMesh(const CityMesh& mesh) {
  const CityMesh solid = withWallTriangles(mesh);
  return checkTriangles(solid, 0, static_cast<uint32_t>(solid.indices.size()));
}

// One building of buildCity's output, walls included.
inline MeshReport checkBuilding(const CityMesh& solid_mesh, std::size_t building) {
  const BuildingDraw& draw = solid_mesh.buildings[building];
  return checkTriangles(solid_mesh, draw.first_index, draw.index_count);
}

}  // namespace polis::test
