#pragma once
// Facade detail assets: small meshes the engine instances over the cell of a grammar terminal
// that names an `asset` (grammar/terminal_info.hpp, Krecklau et al. 2013). One glTF file per
// asset, listed in a catalogue (assets/facade/catalogue.toml):
//   [window]
//   file = "window.gltf"          # relative to the catalogue's folder
//   anchor = "stretch"            # stretch | bottom | top
//   nominal_size_m = [1.2, 1.6]   # the cell size the asset was designed for
//   lod_distance_m = 80.0         # beyond this the engine shades the terminal flat
//
// Asset space (x, y are cell units, z is metres):
//   x in [0, 1] across the cell (the grammar's u direction), y in [0, 1] up the cell (v),
//   z metres out of the wall: z = 0 is the wall plane, z < 0 inside a recess, z > 0 protrudes.
//   The engine scales x by the cell width and y by the cell height (anchor "stretch"), or y by
//   nominal_size_m.y from the cell's bottom ("bottom") or down from its top ("top"), so a
//   railing or a cornice profile keeps its metric height; z is never scaled. Meshes never
//   leave x, y in [0, 1]. Normals are those of the stored mesh: under a non-uniform scale S
//   the engine transforms them by transpose(inverse(S)) and renormalises.
//   Triangles are counter-clockwise seen from outside; every asset is a union of closed,
//   outward-facing solids (faces behind the wall plane are hidden by the wall around the cell).
//   glTF's own frame is the same (+Y up, +Z towards the viewer), so viewers show the front.
//   Per-vertex material: the custom attribute _MATERIAL (SCALAR float, integral values) holds
//   a grammar::Material value, so one mesh carries frame, glass, stone and so on.
#include <cstdint>
#include <filesystem>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "importers/diagnostics.hpp"

namespace polis {

// How the engine maps asset y onto the cell (see above); x always spans the cell width.
enum class AssetAnchor : uint32_t { Stretch, Bottom, Top };
std::string_view assetAnchorName(AssetAnchor anchor);
// "stretch" | "bottom" | "top" -> anchor; false when unknown.
bool assetAnchorFromName(std::string_view name, AssetAnchor& out);

struct FacadeAssetVertex {
  glm::vec3 position{0};      // asset space
  glm::vec3 normal{0, 0, 1};  // unit, asset space
  uint32_t material = 0;      // grammar::Material value
};

struct FacadeAssetMesh {
  std::vector<FacadeAssetVertex> vertices;
  std::vector<uint32_t> indices;  // triangle list, counter-clockwise seen from outside
  glm::vec3 bounds_min{0}, bounds_max{0};
};

// One catalogue table.
struct FacadeAssetEntry {
  std::string name;  // as named by `asset NAME;` in .fgr files
  std::string file;  // glTF path relative to the catalogue's folder
  AssetAnchor anchor = AssetAnchor::Stretch;
  glm::vec2 nominal_size_m{1.0f};
  float lod_distance_m = 60;
};

struct FacadeAsset {
  FacadeAssetEntry entry;
  FacadeAssetMesh mesh;
};

struct FacadeAssetLibrary {
  std::vector<FacadeAsset> assets;  // in name order; only those that loaded
  // nullptr when the asset is absent (the engine then shades its terminals flat).
  const FacadeAsset* find(std::string_view name) const;
};

// Reads the catalogue and every glTF it lists. Never throws: an unreadable catalogue, an entry
// with bad fields, or a missing, corrupt or out-of-contract glTF is one "bad-asset" warning
// naming the file (and the asset), and that asset is left out; the rest still load.
FacadeAssetLibrary loadFacadeAssets(const std::filesystem::path& catalogue,
                                    Diagnostics& diagnostics);

// One asset glTF: the first triangle primitive with POSITION, NORMAL and _MATERIAL. Missing,
// unreadable or inconsistent files give one "bad-asset" warning and std::nullopt.
std::optional<FacadeAssetMesh> loadFacadeAssetGltf(const std::filesystem::path& file,
                                                   Diagnostics& diagnostics);

// glTF 2.0 text with the buffer embedded as base64, so one file per asset. Deterministic:
// the same mesh always gives the same bytes. `name` becomes the mesh and node name.
std::string facadeAssetGltf(const FacadeAssetMesh& mesh, std::string_view name);

// catalogue.toml text for `entries` (with a header comment on the asset space).
std::string facadeAssetCatalogueToml(const std::vector<FacadeAssetEntry>& entries);

}  // namespace polis
