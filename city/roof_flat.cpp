// Flat roofs and the helpers every roof family shares.
#include <cmath>
#include <unordered_map>

#include "city/roof_geometry.hpp"
#include "city/slice_mesh.hpp"

namespace polis::roof {

void buildFlatRoof(const RoofInput& input, std::vector<Surface>& out) {
  const Triangulation& tri = *input.footprint;
  Surface roof;
  roof.normal = glm::dvec3(0, 0, 1);
  roof.vertices.reserve(tri.points.size());
  for (const auto& p : tri.points) roof.vertices.emplace_back(p.x, p.y, input.wall_top_m);
  roof.triangles = tri.triangles;
  out.push_back(std::move(roof));
}

void appendTaggedSurfaces(const SliceMesh& mesh, const std::vector<double>& z, bool smooth,
                          std::vector<Surface>& out) {
  // Tags are small dense integers (plane or skeleton face index), so a map keeps it simple.
  std::unordered_map<int32_t, std::size_t> surface_of_tag;
  std::vector<std::unordered_map<uint32_t, uint32_t>> local;  // mesh vertex -> surface vertex
  const std::size_t base = out.size();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const int32_t tag = mesh.tags[t];
    auto [it, inserted] = surface_of_tag.emplace(tag, out.size());
    if (inserted) {
      out.emplace_back();
      out.back().smooth = smooth;
      local.emplace_back();
    }
    Surface& s = out[it->second];
    auto& remap = local[it->second - base];
    std::array<uint32_t, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = mesh.triangles[t][k];
      auto [r, fresh] = remap.emplace(v, static_cast<uint32_t>(s.vertices.size()));
      if (fresh) s.vertices.emplace_back(mesh.points[v].x, mesh.points[v].y, z[v]);
      tri[k] = r->second;
    }
    s.triangles.push_back(tri);
  }
}

glm::dvec2 compassVector(double degrees) {
  const double r = degrees * (3.14159265358979323846 / 180.0);
  return {std::sin(r), std::cos(r)};
}

}  // namespace polis::roof
