#pragma once
// The street furniture models Polis authors itself (the kinds Kenney's kits lack), written as
// glTF into assets/furniture/ by `polis assets furniture --out assets/furniture` from the
// built-in meshes of city/furniture_mesh.hpp; the catalogue names these files. A unit test
// keeps the committed files equal to this output.
#include <array>
#include <string>
#include <vector>

#include "city/facade_asset_generator.hpp"
#include "importers/furniture_record.hpp"

namespace polis {

inline constexpr std::array kAuthoredFurnitureKinds = {
    FurnitureKind::PostBox, FurnitureKind::Telephone, FurnitureKind::WasteBasket,
    FurnitureKind::Bollard, FurnitureKind::FireHydrant};

// "<kind name>.gltf", e.g. "post_box.gltf".
std::string furnitureAssetFileName(FurnitureKind kind);

// One glTF per kAuthoredFurnitureKinds entry, in that order: the exact bytes the command writes.
std::vector<GeneratedAssetFile> generateFurnitureAssetFiles();

}  // namespace polis
