#pragma once
// Hand-made CityMesh geometry for engine tests (no dependency on the city generator).
#include <cmath>
#include <cstdint>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "city/city_mesh.hpp"

namespace polis::test {

// Appends an axis-aligned box as building `building`: 6 faces, outward normals, CCW from outside.
inline void addBox(CityMesh& mesh, glm::vec3 lo, glm::vec3 hi, glm::vec3 colour) {
  const uint32_t building = static_cast<uint32_t>(mesh.buildings.size());
  const glm::vec3 size = hi - lo;
  const uint32_t first_index = static_cast<uint32_t>(mesh.indices.size());
  auto face = [&](glm::vec3 origin, glm::vec3 u, glm::vec3 v) {
    const glm::vec3 normal = glm::normalize(glm::cross(u, v));
    const uint32_t base = static_cast<uint32_t>(mesh.vertices.size());
    const glm::vec3 corners[4] = {origin, origin + u, origin + u + v, origin + v};
    const glm::vec2 uvs[4] = {
        {0, 0}, {glm::length(u), 0}, {glm::length(u), glm::length(v)}, {0, glm::length(v)}};
    for (int i = 0; i < 4; ++i)
      mesh.vertices.push_back({corners[i], normal, colour, uvs[i], building});
    for (uint32_t index : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + index);
  };
  face({hi.x, lo.y, lo.z}, {0, size.y, 0}, {0, 0, size.z});   // +x
  face({lo.x, hi.y, lo.z}, {0, -size.y, 0}, {0, 0, size.z});  // -x
  face({hi.x, hi.y, lo.z}, {-size.x, 0, 0}, {0, 0, size.z});  // +y
  face({lo.x, lo.y, lo.z}, {size.x, 0, 0}, {0, 0, size.z});   // -y
  face({lo.x, lo.y, hi.z}, {size.x, 0, 0}, {0, size.y, 0});   // +z (roof)
  face({lo.x, lo.y, lo.z}, {0, size.y, 0}, {size.x, 0, 0});   // -z

  BuildingDraw draw;
  draw.osm_id = building + 1;
  draw.first_index = first_index;
  draw.index_count = static_cast<uint32_t>(mesh.indices.size()) - first_index;
  draw.bounds_min = lo;
  draw.bounds_max = hi;
  mesh.buildings.push_back(draw);
  if (building == 0) {
    mesh.bounds_min = lo;
    mesh.bounds_max = hi;
  } else {
    mesh.bounds_min = glm::min(mesh.bounds_min, lo);
    mesh.bounds_max = glm::max(mesh.bounds_max, hi);
  }
}

inline float srgbEncode(float linear) {
  const float c = glm::clamp(linear, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

inline uint8_t srgbByte(float linear) {
  return static_cast<uint8_t>(std::lround(srgbEncode(linear) * 255.0f));
}

}  // namespace polis::test
