#pragma once
// Solid primitives for the facade detail assets (city/facade_asset_generator.hpp). Shapes are
// given in metres of the asset's nominal cell (x across, y up, z out of the wall) and stored
// in asset space (importers/facade_assets.hpp): x / width, y / height, z unchanged.
//
// Every call adds one closed, outward-facing solid with flat faces (each face has its own
// vertices and its Newell normal). Solids of one asset may interpenetrate but must not share
// an edge or a visible face: overlap them by a few millimetres instead, so the union stays a
// set of 2-manifolds and coplanar faces never fight in the depth test.
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "grammar/terminal_info.hpp"
#include "importers/facade_assets.hpp"

namespace polis {

using AssetOutline = std::vector<glm::vec2>;

class AssetMeshBuilder {
 public:
  explicit AssetMeshBuilder(glm::vec2 nominal_size_m);

  // Axis-aligned box between two corners.
  void box(glm::vec3 lo, glm::vec3 hi, grammar::Material material);
  // Simple polygon (x, y; either winding, no three consecutive collinear points) extruded
  // from z0 to z1 > z0.
  void prism(const AssetOutline& outline, float z0, float z1, grammar::Material material);
  // Simple polygon in (z, y) swept along x from x0 to x1 > x0: mouldings, sills, steps.
  void sweepX(const AssetOutline& profile, float x0, float x1, grammar::Material material);
  // The frame between two loops in (x, y), `inner` inside `outer`, both the same length and
  // counter-clockwise, vertex i of one facing vertex i of the other so each (outer i, outer
  // i+1, inner i+1, inner i) is a convex quad; extruded from z0 to z1 > z0.
  void ring(const AssetOutline& outer, const AssetOutline& inner, float z0, float z1,
            grammar::Material material);

  std::size_t triangleCount() const { return m_mesh.indices.size() / 3; }
  // The mesh with its bounds.
  FacadeAssetMesh finish() const;

 private:
  // One planar face: corners in metres (counter-clockwise seen from outside) and triangles
  // as corner indices.
  void face(const std::vector<glm::vec3>& corners, const std::vector<uint32_t>& triangles,
            grammar::Material material);
  // Extrudes `outline` (u, v) along axis_u x axis_v from t0 to t1.
  void extrude(AssetOutline outline, glm::vec3 axis_u, glm::vec3 axis_v, float t0, float t1,
               grammar::Material material);

  glm::vec2 m_size_m;
  FacadeAssetMesh m_mesh;
};

// Counter-clockwise loop: the rectangle [x0, x1] x [y0, y1] as four corners.
AssetOutline rectLoop(float x0, float y0, float x1, float y1);
// Counter-clockwise loop: bottom corners, then a round arch from the right springing point
// (x1, spring_y) over the top (reaching top_y) to the left one, `segments` chords.
AssetOutline archLoop(float x0, float y0, float x1, float spring_y, float top_y, int segments);
// The rectangle [x0, x1] x [y0, y1] sampled to pair with archLoop(..., segments): the same
// length, the arch's quarter points landing on the top corners. segments % 4 == 0.
AssetOutline archFrameLoop(float x0, float y0, float x1, float spring_y, float y1, int segments);
// Triangles of a simple counter-clockwise polygon by ear clipping (indices into `polygon`).
std::vector<uint32_t> triangulateOutline(const AssetOutline& polygon);

}  // namespace polis
