#pragma once
// A planar triangle mesh that can be cut along level sets of affine fields (private to city/).
// Roofs whose height is piecewise linear over the footprint are built by cutting the footprint
// triangulation along every kink line, so each triangle lies on one planar roof piece. Cuts
// split shared edges once (edge map), so the result never has T-junctions, and vertices on
// the footprint outline remember which outline edge they lie on so gable walls can follow.
#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <vector>

#include "city/triangulate.hpp"
#include "importers/building_record.hpp"

namespace polis {

class SliceMesh {
 public:
  SliceMesh() = default;
  // From a footprint triangulation; `polygon` gives the ring structure behind the sources.
  SliceMesh(const Triangulation& triangulation, const Polygon& polygon);

  uint32_t addVertex(glm::dvec2 p, double time = 0, int32_t ring_vertex = -1);
  void addTriangle(uint32_t a, uint32_t b, uint32_t c, int32_t tag = 0);

  // Cuts every triangle crossed by the line dot(normal, p) == offset.
  void sliceByLine(glm::dvec2 normal, double offset);
  // Cuts along the level set time == level (time is interpolated linearly along edges).
  void sliceByTime(double level);

  // For each outline edge (indexed like the input vertex that starts it): the mesh vertices
  // along it from start to end, or empty when the edge is not present intact.
  std::vector<std::vector<uint32_t>> outlineChains() const;

  std::vector<glm::dvec2> points;
  std::vector<double> time;
  std::vector<std::array<uint32_t, 3>> triangles;
  std::vector<int32_t> tags;  // per triangle; pieces inherit their parent's tag

 private:
  void slice(const std::vector<double>& field, double level, bool exact_time);
  int32_t commonOutlineEdge(uint32_t a, uint32_t b) const;

  std::vector<int32_t> m_ring_vertex;  // per vertex: input vertex index or -1
  std::vector<int32_t> m_ring_edge;    // per vertex: outline edge whose interior holds it, or -1
  std::vector<uint32_t> m_ring_next;   // per input vertex: next input vertex of its ring
  std::vector<uint32_t> m_ring_prev;
};

}  // namespace polis
