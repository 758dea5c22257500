#pragma once
// Fitting ground layers and terrain together, after both were built (CPU-side, no Vulkan).
//
// Ground layers draped with ground_height = Terrain::surfaceHeightAt have their vertices on the
// terrain, but a triangle whose corners lie on the surface still cuts through it wherever it
// spans a crease of the terrain mesh (a grid line or a cell diagonal): by up to a few metres on
// Monaco's slopes, far more than the layers' centimetre offsets or any depth bias. So the
// layers are cut along the terrain mesh's own lines until each triangle lies within one terrain
// triangle; then every piece is parallel to the terrain under it, at the layer's offset.
#include <glm/vec3.hpp>
#include <vector>

#include "city/ground_layers.hpp"
#include "city/terrain.hpp"

namespace polis {

// Vertices further than this from the surface are not on the ground (bridge decks, ramps
// high up): their triangles are kept as built.
inline constexpr double kDrapeMaxOffsetM = 0.5;

// Cuts every ground-layer triangle that lies on `terrain` (all corners within
// kDrapeMaxOffsetM of the surface, Structures excepted) along the terrain's grid lines and
// cell diagonals; new corners take the surface height plus the offset interpolated from the
// triangle's corners. Normals of the cut triangles are the terrain's own (interpolated vertex
// normals, as the terrain mesh is shaded), so layers and terrain shade alike. Draw ranges,
// bounds and the rest of `mesh` are updated; indices stay within each draw's range order.
// Flat terrain: nothing to do. Exact inside the terrain's extent where its cells are whole
// (the extent is best aligned to the chunk size; see Terrain).
void conformGroundToTerrain(GroundMesh& mesh, const Terrain& terrain);

// Colours terrain vertices at or below `sea_z` (local height) as `colour` with an upward
// normal: DEMs such as SRTM give the open sea as elevation 0, and the sea is a coastline in
// OSM, not an area the ground layers could fill.
void paintSea(std::vector<TerrainChunk>& chunks, double sea_z, glm::vec3 colour);

}  // namespace polis
