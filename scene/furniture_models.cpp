#include "scene/furniture_models.hpp"

#include "scene/data_paths.hpp"
#include "scene/solid_model.hpp"
#include "city/furniture_mesh.hpp"
#include "importers/gltf_model.hpp"

namespace polis {

FurnitureModelMeshes loadFurnitureModels(const FurnitureCatalogue& catalogue,
                                         const std::filesystem::path& scene_dir,
                                         Diagnostics& diagnostics) {
  FurnitureModelMeshes models;
  for (std::size_t kind = 0; kind < kFurnitureKindCount; ++kind) {
    const std::string& name = catalogue.models[kind];
    bool loaded = false;
    if (!name.empty() && !name.starts_with(kBuiltinModelPrefix)) {
      const DataLookup lookup = findDataFile(name, scene_dir);
      loaded = lookup.found && loadSolidModel(*lookup.found, diagnostics, models.vertices[kind],
                                              models.indices[kind]);
    }
    models.from_file[kind] = loaded;
    if (!loaded) {
      // Built in, or a model that is missing or draws its shape with alpha (no textures here).
      PropMesh built = buildFurnitureMesh(static_cast<FurnitureKind>(kind));
      models.vertices[kind] = std::move(built.vertices);
      models.indices[kind] = std::move(built.indices);
    }
  }
  return models;
}

FurnitureStyles placementStyles(const FurnitureCatalogue& catalogue,
                                const FurnitureModelMeshes& models) {
  FurnitureStyles styles = catalogue.styles;
  for (std::size_t kind = 0; kind < kFurnitureKindCount; ++kind)
    if (!models.from_file[kind]) styles[kind].yaw_deg = 0;
  return styles;
}

FurnitureDraws furnitureDraws(const FurnitureModelMeshes& models,
                              const std::vector<FurnitureInstance>& furniture) {
  FurnitureDraws draws;
  for (const FurnitureInstance& f : furniture) {
    InstancePlacement p;
    p.position = f.position;
    p.height_m = f.height_m;
    p.horizontal_scale_m = f.height_m;  // the model's own proportions
    p.rotation_rad = f.rotation_rad;
    draws.placements[static_cast<std::size_t>(f.kind)].push_back(p);
  }
  for (std::size_t kind = 0; kind < kFurnitureKindCount; ++kind) {
    if (models.indices[kind].empty() || draws.placements[kind].empty()) continue;
    draws.meshes.push_back({models.vertices[kind], models.indices[kind], draws.placements[kind]});
  }
  return draws;
}

}  // namespace polis
