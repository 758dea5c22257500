#include "city/facade_asset_generator.hpp"

#include <array>

#include "city/facade_asset_shapes.hpp"

namespace polis {
namespace {

struct AssetDesign {
  std::string_view name;
  glm::vec2 nominal_size_m;
  AssetAnchor anchor;
  // Beyond this the engine shades the terminal flat: where a reveal or a moulding is about a
  // pixel deep at 1280 px over 55 degrees (about 1 px per 6 cm at 80 m).
  float lod_distance_m;
  FacadeAssetMesh (*build)(glm::vec2 size_m);
};

// Nominal sizes are those of the cells the library grammars give these terminals
// (grammar/library/residential.fgr, commercial.fgr, church.fgr). Balconies keep their 1 m
// railing and cornices their profile whatever the cell's height.
const std::array<AssetDesign, 10> kDesigns = {{
    {"window", {1.2f, 1.6f}, AssetAnchor::Stretch, 80, asset_shapes::window},
    {"window_arched", {1.2f, 1.8f}, AssetAnchor::Stretch, 80, asset_shapes::windowArched},
    {"door", {1.2f, 2.3f}, AssetAnchor::Stretch, 60, asset_shapes::door},
    {"door_main", {1.6f, 2.8f}, AssetAnchor::Stretch, 80, asset_shapes::doorMain},
    {"balcony", {1.2f, 1.0f}, AssetAnchor::Bottom, 120, asset_shapes::balcony},
    {"cornice", {1.0f, 0.45f}, AssetAnchor::Top, 150, asset_shapes::cornice},
    {"sill", {1.2f, 0.06f}, AssetAnchor::Stretch, 50, asset_shapes::sill},
    {"shop_window", {2.4f, 2.2f}, AssetAnchor::Stretch, 80, asset_shapes::shopWindow},
    {"sign", {2.4f, 0.5f}, AssetAnchor::Stretch, 60, asset_shapes::sign},
    {"pilaster", {0.5f, 3.0f}, AssetAnchor::Stretch, 120, asset_shapes::pilaster},
}};

const AssetDesign* findDesign(std::string_view name) {
  for (const AssetDesign& d : kDesigns)
    if (d.name == name) return &d;
  return nullptr;
}

}  // namespace

std::vector<FacadeAssetEntry> defaultFacadeAssetEntries() {
  std::vector<FacadeAssetEntry> entries;
  for (const AssetDesign& d : kDesigns) {
    FacadeAssetEntry e;
    e.name = std::string(d.name);
    e.file = e.name + ".gltf";
    e.anchor = d.anchor;
    e.nominal_size_m = d.nominal_size_m;
    e.lod_distance_m = d.lod_distance_m;
    entries.push_back(std::move(e));
  }
  return entries;
}

std::optional<FacadeAssetMesh> buildFacadeAssetMesh(std::string_view name) {
  const AssetDesign* d = findDesign(name);
  if (!d) return std::nullopt;
  return d->build(d->nominal_size_m);
}

std::vector<GeneratedAssetFile> generateFacadeAssetFiles() {
  std::vector<GeneratedAssetFile> files;
  const std::vector<FacadeAssetEntry> entries = defaultFacadeAssetEntries();
  for (const FacadeAssetEntry& e : entries)
    files.push_back({e.file, facadeAssetGltf(*buildFacadeAssetMesh(e.name), e.name)});
  files.push_back({"catalogue.toml", facadeAssetCatalogueToml(entries)});
  return files;
}

}  // namespace polis
