#pragma once
// The tree models, glTF (Kenney's CC0 retro urban kit) found through the data lookup like the
// OSM file, and the upload of a city's tree instances as one instanced mesh per model.
#include <array>
#include <filesystem>
#include <span>
#include <vector>

#include "city/city_mesh.hpp"
#include "city/vegetation.hpp"
#include "engine/modules/instanced_module.hpp"
#include "engine/renderer.hpp"
#include "importers/diagnostics.hpp"

namespace polis {

// One model per TreeModel kind, normalised (base at the origin, 1 m tall, Z-up). The glTF model
// when it is solid geometry; the built-in low-poly tree (city/tree_mesh.hpp) when the file is
// missing, unreadable ("bad-model" warning) or draws its shape with alpha, as Kenney's
// tree cards do: the renderer has no textures.
struct TreeModelMeshes {
  std::array<std::vector<CityVertex>, kTreeModelCount> vertices;
  std::array<std::vector<uint32_t>, kTreeModelCount> indices;
};

TreeModelMeshes loadTreeModels(const std::filesystem::path& scene_dir, Diagnostics& diagnostics);

// Replaces the renderer's instanced models with `trees` drawn with `models`, and `also` (the
// street furniture) in the same call.
void uploadTrees(Renderer& renderer, const TreeModelMeshes& models,
                 const std::vector<TreeInstance>& trees, std::span<const InstancedMesh> also = {});

}  // namespace polis
