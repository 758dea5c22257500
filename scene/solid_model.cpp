#include "scene/solid_model.hpp"

#include "importers/gltf_model.hpp"

namespace polis {

bool loadSolidModel(const std::filesystem::path& file, Diagnostics& diagnostics,
                    std::vector<CityVertex>& vertices, std::vector<uint32_t>& indices) {
  std::optional<ModelMesh> mesh = loadGltfModel(file, diagnostics);
  if (!mesh || mesh->uses_alpha) return false;
  normalizeModelUpright(*mesh);
  vertices.clear();
  vertices.reserve(mesh->positions.size());
  for (std::size_t i = 0; i < mesh->positions.size(); ++i)
    vertices.push_back({mesh->positions[i], mesh->normals[i], mesh->colours[i], glm::vec2(-1), 0});
  indices = std::move(mesh->indices);
  return true;
}

}  // namespace polis
