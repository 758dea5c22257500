#include "scene/tree_models.hpp"

#include "scene/data_paths.hpp"
#include "scene/solid_model.hpp"
#include "city/tree_mesh.hpp"
#include "importers/gltf_model.hpp"

namespace polis {
namespace {

// Indexed by TreeModel. Kenney's retro urban kit trees are alpha-blended picture cards (leaves
// in treeA/treeB.png), so loadSolidModel refuses them and the built-in low-poly trees stand in.
// Drawing the cards would need a texture set in the instanced module, texture sampling in both
// passes and an alpha test (discard) in the depth prepass, which then loses early depth
// testing for every tree fragment (the colour pass's EQUAL test would reject the holes). Not
// worth it for cards that read as flat crosses from above; the suburban roads kit's solid
// trees were tried instead and rejected: their cyan palette and orange trunks clash.
constexpr std::array<const char*, kTreeModelCount> kModelFiles{
    "tree-large.glb", "tree-small.glb", "tree-park-large.glb", "tree-pine-large.glb",
    "tree-pine-small.glb"};
constexpr const char* kModelDir = "models/kenney-cc0/retro_urban_kit";

}  // namespace

TreeModelMeshes loadTreeModels(const std::filesystem::path& scene_dir, Diagnostics& diagnostics) {
  TreeModelMeshes models;
  for (std::size_t kind = 0; kind < kTreeModelCount; ++kind) {
    const std::filesystem::path name = std::filesystem::path(kModelDir) / kModelFiles[kind];
    const DataLookup lookup = findDataFile(name, scene_dir);
    if (!lookup.found ||
        !loadSolidModel(*lookup.found, diagnostics, models.vertices[kind], models.indices[kind])) {
      // No model, or one whose shape is an alpha texture: the built-in low-poly tree.
      PropMesh built = buildTreeMesh(static_cast<TreeModel>(kind));
      models.vertices[kind] = std::move(built.vertices);
      models.indices[kind] = std::move(built.indices);
    }
  }
  return models;
}

void uploadTrees(Renderer& renderer, const TreeModelMeshes& models,
                 const std::vector<TreeInstance>& trees, std::span<const InstancedMesh> also) {
  std::array<std::vector<InstancePlacement>, kTreeModelCount> placements;
  for (const TreeInstance& tree : trees) {
    InstancePlacement p;
    p.position = tree.position;
    p.height_m = tree.height_m;
    p.horizontal_scale_m = tree.height_m * tree.crown_scale;
    p.rotation_rad = tree.rotation_rad;
    placements[static_cast<std::size_t>(tree.model)].push_back(p);
  }
  std::vector<InstancedMesh> meshes;
  for (std::size_t kind = 0; kind < kTreeModelCount; ++kind) {
    if (models.indices[kind].empty() || placements[kind].empty()) continue;
    meshes.push_back({models.vertices[kind], models.indices[kind], placements[kind]});
  }
  meshes.insert(meshes.end(), also.begin(), also.end());
  renderer.module<InstancesModule>().set(meshes);
}

}  // namespace polis
