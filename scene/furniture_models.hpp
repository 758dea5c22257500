#pragma once
// The street furniture models named by the catalogue (assets/furniture/catalogue.toml): glTF
// found through the data lookup, or the built-in meshes of city/furniture_mesh.hpp; and their
// instanced draws, which go to the renderer in the same InstancesModule::set call as the trees.
#include <array>
#include <filesystem>
#include <vector>

#include "city/city_mesh.hpp"
#include "city/furniture_catalogue.hpp"
#include "city/street_furniture.hpp"
#include "engine/modules/instanced_module.hpp"
#include "engine/renderer.hpp"
#include "importers/diagnostics.hpp"

namespace polis {

// Where the data lookup finds the catalogue (the source tree has it).
inline constexpr const char* kFurnitureCatalogueName = "assets/furniture/catalogue.toml";

// One model per FurnitureKind, normalised (base at the origin, 1 m tall, Z-up, front -Y).
struct FurnitureModelMeshes {
  std::array<std::vector<CityVertex>, kFurnitureKindCount> vertices;
  std::array<std::vector<uint32_t>, kFurnitureKindCount> indices;
  std::array<bool, kFurnitureKindCount> from_file{};  // false: the built-in mesh stands in
};

// A glTF model that is missing, unreadable or an alpha card falls back to the built-in mesh.
FurnitureModelMeshes loadFurnitureModels(const FurnitureCatalogue& catalogue,
                                         const std::filesystem::path& scene_dir,
                                         Diagnostics& diagnostics);

// The catalogue's styles for placement. A yaw_deg is written for the catalogue's model file:
// where the built-in mesh stands in for it (already front -Y), the turn is dropped.
FurnitureStyles placementStyles(const FurnitureCatalogue& catalogue,
                                const FurnitureModelMeshes& models);

// The draws for `furniture`; `meshes` point into `placements` and `models`, so both must
// outlive the InstancesModule::set call that takes them.
struct FurnitureDraws {
  std::array<std::vector<InstancePlacement>, kFurnitureKindCount> placements;
  std::vector<InstancedMesh> meshes;
};
FurnitureDraws furnitureDraws(const FurnitureModelMeshes& models,
                              const std::vector<FurnitureInstance>& furniture);

}  // namespace polis
