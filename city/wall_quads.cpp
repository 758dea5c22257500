#include "city/wall_quads.hpp"

#include <algorithm>
#include <vector>

namespace polis {

CityMesh withWallTriangles(const CityMesh& mesh) {
  CityMesh out;
  out.vertices = mesh.vertices;
  out.facades = mesh.facades;
  out.bounds_min = mesh.bounds_min;
  out.bounds_max = mesh.bounds_max;
  out.buildings = mesh.buildings;
  out.vertices.reserve(mesh.vertices.size() + mesh.facades.size() * 4);
  out.indices.reserve(mesh.indices.size() + mesh.facades.size() * 6);
  // Walls of buildings without a BuildingDraw (appendBuilding used alone) go last.
  std::vector<std::vector<uint32_t>> walls_of(mesh.buildings.size() + 1);
  for (uint32_t f = 0; f < mesh.facades.size(); ++f)
    walls_of[std::min<std::size_t>(mesh.facades[f].building, mesh.buildings.size())].push_back(f);
  auto emitWalls = [&](const std::vector<uint32_t>& walls) {
    for (uint32_t f : walls) {
      const FacadeFrame& frame = mesh.facades[f];
      const auto base = static_cast<uint32_t>(out.vertices.size());
      const glm::vec3 a = frame.start_base, t = frame.end_top;
      const auto w = static_cast<float>(frame.width_m), h = static_cast<float>(frame.height_m);
      const glm::vec3 n = frame.normal;
      const glm::vec3 c = frame.wall_colour;
      out.vertices.push_back({a, n, c, {0, 0}, frame.building});
      out.vertices.push_back({{t.x, t.y, a.z}, n, c, {w, 0}, frame.building});
      out.vertices.push_back({t, n, c, {w, h}, frame.building});
      out.vertices.push_back({{a.x, a.y, t.z}, n, c, {0, h}, frame.building});
      out.indices.insert(out.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  };
  std::vector<bool> covered(mesh.indices.size(), false);
  for (std::size_t b = 0; b < mesh.buildings.size(); ++b) {
    const BuildingDraw& source = mesh.buildings[b];
    BuildingDraw& draw = out.buildings[b];
    draw.first_index = static_cast<uint32_t>(out.indices.size());
    out.indices.insert(out.indices.end(), mesh.indices.begin() + source.first_index,
                       mesh.indices.begin() + source.first_index + source.index_count);
    for (uint32_t i = source.first_index; i < source.first_index + source.index_count; ++i)
      covered[i] = true;
    emitWalls(walls_of[b]);
    draw.index_count = static_cast<uint32_t>(out.indices.size()) - draw.first_index;
  }
  // Triangles outside every building's range (appendBuilding used alone) are kept at the end.
  for (std::size_t i = 0; i + 3 <= mesh.indices.size(); i += 3)
    if (!covered[i])
      out.indices.insert(out.indices.end(), {mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]});
  emitWalls(walls_of.back());
  return out;
}

}  // namespace polis
