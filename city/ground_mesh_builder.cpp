// Triangle buckets per (layer, material) and their concatenation into one GroundMesh.
#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "city/ground_builder.hpp"

namespace polis {
namespace {

// Step of the finite differences that give draped vertices their terrain normal.
constexpr double kNormalStepM = 0.5;

CityVertex makeVertex(glm::dvec3 p, glm::vec3 normal, glm::vec3 colour) {
  CityVertex v;
  v.position = glm::vec3(p);
  v.normal = normal;
  v.colour = colour;
  v.facade_uv = glm::vec2(-1.0f);
  v.building = kNoBuilding;
  return v;
}

}  // namespace

double GroundMeshBuilder::groundAt(glm::dvec2 p) const {
  return m_options.ground_height ? m_options.ground_height(p.x, p.y) : 0.0;
}

GroundMeshBuilder::Bucket& GroundMeshBuilder::bucket(GroundLayer layer, GroundMaterial material) {
  return m_buckets[{layer, material}];
}

void GroundMeshBuilder::addTriangulation(GroundLayer layer, GroundMaterial material,
                                         const Triangulation& tri, double z_offset) {
  Bucket& b = bucket(layer, material);
  const glm::vec3 colour = groundMaterialColour(material);
  const auto base = static_cast<uint32_t>(b.vertices.size());
  for (const auto& p : tri.points) {
    glm::vec3 normal(0, 0, 1);
    double z = z_offset;
    if (draped()) {
      z += groundAt(p);
      const double dx =
          groundAt(p + glm::dvec2(kNormalStepM, 0)) - groundAt(p - glm::dvec2(kNormalStepM, 0));
      const double dy =
          groundAt(p + glm::dvec2(0, kNormalStepM)) - groundAt(p - glm::dvec2(0, kNormalStepM));
      normal = glm::vec3(glm::normalize(glm::dvec3(-dx, -dy, 2 * kNormalStepM)));
    }
    b.vertices.push_back(makeVertex({p.x, p.y, z}, normal, colour));
  }
  for (const auto& t : tri.triangles) {
    for (uint32_t i : t) b.indices.push_back(base + i);
  }
}

void GroundMeshBuilder::addQuad(GroundLayer layer, GroundMaterial material,
                                const std::array<glm::dvec3, 4>& q) {
  glm::dvec3 n = glm::cross(q[1] - q[0], q[2] - q[0]) + glm::cross(q[2] - q[0], q[3] - q[0]);
  const double len = glm::length(n);
  if (!(len > 1e-12)) return;  // degenerate: nothing visible
  n /= len;
  Bucket& b = bucket(layer, material);
  const glm::vec3 colour = groundMaterialColour(material);
  const auto base = static_cast<uint32_t>(b.vertices.size());
  for (const auto& p : q) b.vertices.push_back(makeVertex(p, glm::vec3(n), colour));
  for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) b.indices.push_back(base + i);
}

void GroundMeshBuilder::addTriangle(GroundLayer layer, GroundMaterial material,
                                    const std::array<glm::dvec3, 3>& t) {
  glm::dvec3 n = glm::cross(t[1] - t[0], t[2] - t[0]);
  const double len = glm::length(n);
  if (!(len > 1e-12)) return;
  n /= len;
  Bucket& b = bucket(layer, material);
  const glm::vec3 colour = groundMaterialColour(material);
  const auto base = static_cast<uint32_t>(b.vertices.size());
  for (const auto& p : t) b.vertices.push_back(makeVertex(p, glm::vec3(n), colour));
  for (uint32_t i : {0u, 1u, 2u}) b.indices.push_back(base + i);
}

void GroundMeshBuilder::addPolygonStats(GroundLayer layer, GroundMaterial material,
                                        std::size_t polygons, double area_m2) {
  Bucket& b = bucket(layer, material);
  b.polygons += polygons;
  b.area_m2 += area_m2;
}

void GroundMeshBuilder::reserve(GroundLayer layer, GroundMaterial material, std::size_t vertices,
                                std::size_t indices) {
  Bucket& b = bucket(layer, material);
  b.vertices.reserve(b.vertices.size() + vertices);
  b.indices.reserve(b.indices.size() + indices);
}

GroundMesh GroundMeshBuilder::finish() {
  GroundMesh mesh;
  std::size_t vertices = 0, indices = 0;
  for (const auto& [key, b] : m_buckets) {
    vertices += b.vertices.size();
    indices += b.indices.size();
  }
  mesh.vertices.reserve(vertices);
  mesh.indices.reserve(indices);
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  // std::map orders by (layer, material): the documented draw order.
  for (auto& [key, b] : m_buckets) {
    if (b.indices.empty() && b.polygons == 0) continue;
    GroundDraw draw;
    draw.layer = key.first;
    draw.material = key.second;
    draw.first_index = static_cast<uint32_t>(mesh.indices.size());
    draw.index_count = static_cast<uint32_t>(b.indices.size());
    draw.polygon_count = static_cast<uint32_t>(b.polygons);
    draw.area_m2 = b.area_m2;
    const auto base = static_cast<uint32_t>(mesh.vertices.size());
    for (const auto& v : b.vertices) {
      lo = glm::min(lo, v.position);
      hi = glm::max(hi, v.position);
    }
    mesh.vertices.insert(mesh.vertices.end(), b.vertices.begin(), b.vertices.end());
    for (uint32_t i : b.indices) mesh.indices.push_back(base + i);
    mesh.draws.push_back(draw);
    b = Bucket{};
  }
  if (!mesh.vertices.empty()) {
    mesh.bounds_min = lo;
    mesh.bounds_max = hi;
  }
  return mesh;
}

}  // namespace polis
