#pragma once
// Walls as triangles, for whoever needs the whole solid on the CPU (mesh checks, exports):
// the renderer draws walls straight from their FacadeFrames instead.
#include "city/city_mesh.hpp"

namespace polis {

// A copy of `mesh` in which every building's index range also holds its walls: two triangles
// per FacadeFrame, wound counter-clockwise seen from outside, with the frame's corners bit for
// bit, the outward normal, the wall colour, facade_uv = (metres along, metres up) and the
// building index. BuildingDraw ranges, CityMeshRange-free. Facades are kept.
CityMesh withWallTriangles(const CityMesh& mesh);

}  // namespace polis
