#include "city/furniture_assets.hpp"

#include "city/furniture_mesh.hpp"
#include "importers/gltf_model.hpp"

namespace polis {
namespace {

// The built-in mesh in glTF's frame: Z-up with front -Y becomes Y-up with front +Z, the inverse
// of normalizeModelUpright's turn, so loading gives the built-in mesh back.
ModelMesh toGltfFrame(const PropMesh& prop) {
  auto toYUp = [](glm::vec3 v) { return glm::vec3(v.x, v.z, -v.y); };
  ModelMesh mesh;
  for (const CityVertex& v : prop.vertices) {
    mesh.positions.push_back(toYUp(v.position));
    mesh.normals.push_back(toYUp(v.normal));
    mesh.colours.push_back(v.colour);
  }
  mesh.indices = prop.indices;
  return mesh;
}

}  // namespace

std::string furnitureAssetFileName(FurnitureKind kind) {
  return std::string(kFurnitureKindNames[static_cast<std::size_t>(kind)]) + ".gltf";
}

std::vector<GeneratedAssetFile> generateFurnitureAssetFiles() {
  std::vector<GeneratedAssetFile> files;
  for (FurnitureKind kind : kAuthoredFurnitureKinds) {
    const std::string_view name = kFurnitureKindNames[static_cast<std::size_t>(kind)];
    files.push_back(
        {furnitureAssetFileName(kind),
         modelMeshGltf(toGltfFrame(buildFurnitureMesh(kind)), name, "polis assets furniture")});
  }
  return files;
}

}  // namespace polis
