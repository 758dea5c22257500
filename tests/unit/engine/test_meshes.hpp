#pragma once
// Hand-made engine input geometry for engine tests (boxes as buildings, no wall).
#include <cmath>
#include <cstdint>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <vector>

#include "engine/modules/buildings_module.hpp"
#include "engine/modules/facade_module.hpp"
#include "engine/modules/ground_module.hpp"
#include "engine/renderer.hpp"

namespace polis::test {

// Buildings as the renderer takes them: each box one object.
struct TestMesh {
  std::vector<MeshVertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<MeshRange> objects;
  MeshInput input() const { return {vertices, indices, objects}; }
  // The boxes as the renderer's only buildings, no wall, on the flat ground quad under them
  // (as a city without terrain: scene/city_modules.hpp).
  void show(Renderer& renderer) const {
    renderer.module<BuildingsModule>().clear();
    renderer.module<FacadeModule>().clear();
    renderer.module<BuildingsModule>().append(input());
    const GrowingBounds& bounds = renderer.module<BuildingsModule>().bounds();
    renderer.module<FlatGroundModule>().cover(bounds.empty() ? glm::vec3(0) : bounds.min,
                                              bounds.empty() ? glm::vec3(0) : bounds.max);
  }
};

// Appends an axis-aligned box as object `building`: 6 faces, outward normals, CCW from outside.
inline void addBox(TestMesh& mesh, glm::vec3 lo, glm::vec3 hi, glm::vec3 colour) {
  const uint32_t building = static_cast<uint32_t>(mesh.objects.size());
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

  mesh.objects.push_back({first_index, static_cast<uint32_t>(mesh.indices.size()) - first_index});
}

inline float srgbEncode(float linear) {
  const float c = glm::clamp(linear, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

inline uint8_t srgbByte(float linear) {
  return static_cast<uint8_t>(std::lround(srgbEncode(linear) * 255.0f));
}

}  // namespace polis::test
