#pragma once
// The shape of each default facade asset (city/facade_asset_generator.hpp), one function per
// asset, in metres of the nominal cell `size_m` (x across, y up, z out of the wall).
#include <glm/vec2.hpp>

#include "city/facade_asset_builder.hpp"

namespace polis::asset_shapes {

// Openings (facade_asset_openings.cpp).
FacadeAssetMesh window(glm::vec2 size_m);
FacadeAssetMesh windowArched(glm::vec2 size_m);
FacadeAssetMesh door(glm::vec2 size_m);
FacadeAssetMesh doorMain(glm::vec2 size_m);
FacadeAssetMesh shopWindow(glm::vec2 size_m);

// Trim (facade_asset_trim.cpp).
FacadeAssetMesh balcony(glm::vec2 size_m);
FacadeAssetMesh cornice(glm::vec2 size_m);
FacadeAssetMesh sill(glm::vec2 size_m);
FacadeAssetMesh sign(glm::vec2 size_m);
FacadeAssetMesh pilaster(glm::vec2 size_m);

// A stone sill across [x0, x1], `height_m` tall at the wall, its sloped top falling to the
// front, reaching from back_z (inside the wall or reveal) to 6 cm out of the wall, with a
// drip groove under the nose so rain drops off instead of running down the wall. 28 triangles.
void addSill(AssetMeshBuilder& builder, float x0, float x1, float height_m, float back_z);

}  // namespace polis::asset_shapes
