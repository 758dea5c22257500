#pragma once
// The facade detail assets Polis ships in assets/facade/: one generated mesh per name of
// grammar::CompileOptions::defaultAssets(), shaped for Gruenderzeit facades seen from 5 to
// 50 m (Aachen's Frankenberger Viertel). `polis assets facades --out assets/facade` writes
// them; a unit test keeps the committed files equal to this output.
//
// Each asset is designed in metres for a nominal cell (FacadeAssetEntry::nominal_size_m) and
// stored in asset space (importers/facade_assets.hpp): profiles and reveals are nominal
// metres across the cell and stretch with it, depths (z) stay metric.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "importers/facade_assets.hpp"

namespace polis {

// One catalogue entry per default asset, in CompileOptions::defaultAssets() order, with the
// file name "<name>.gltf", its anchor, nominal cell size and LOD switch distance.
std::vector<FacadeAssetEntry> defaultFacadeAssetEntries();

// The mesh of a default asset; std::nullopt for a name that is not one.
std::optional<FacadeAssetMesh> buildFacadeAssetMesh(std::string_view name);

struct GeneratedAssetFile {
  std::string name;  // file name inside the asset folder
  std::string text;
};

// Every asset's glTF, then catalogue.toml: the exact bytes `polis assets facades` writes.
std::vector<GeneratedAssetFile> generateFacadeAssetFiles();

}  // namespace polis
