// The registered facade module over its walls (facade_module.hpp): what outlives a new city.
#include "engine/modules/facade_module.hpp"

namespace polis {

FacadeWalls* FacadeModule::currentWalls() const { return static_cast<FacadeWalls*>(content()); }

FacadeWalls& FacadeModule::walls() {
  if (empty()) clear();
  return *currentWalls();
}

void FacadeModule::clear() {
  replace(createFacadeWalls(gpu_));
  FacadeWalls& created = *currentWalls();
  if (!color_spirv_.empty()) created.setColorShader(color_spirv_, grammar_for_bin_);
  created.setProxyShader(proxy_spirv_, proxy_depth_m_, proxy_lod_m_);
  if (sign_atlas_) created.setSignAtlas(*sign_atlas_);
  applyDetailAssets();
  bounds_ = {};
}

void FacadeModule::append(const WallsInput& input) {
  FacadeWalls& target = walls();
  const MemoryKindScope kind(gpu_.allocator, MemoryKind::Buildings);
  target.append(input);
  addBounds(input);
}

uint64_t FacadeModule::setPiece(uint64_t key, const WallsInput& input) {
  FacadeWalls& target = walls();
  const MemoryKindScope kind(gpu_.allocator, MemoryKind::Buildings);
  const VkDeviceSize before = gpu_.allocator.allocated_bytes[static_cast<int>(MemoryKind::Buildings)];
  target.setPiece(key, input);
  addBounds(input);
  return gpu_.allocator.allocated_bytes[static_cast<int>(MemoryKind::Buildings)] - before;
}

void FacadeModule::addBounds(const WallsInput& input) {
  for (const gpu::FacadeInstance& wall : input.walls) {
    bounds_.add(wallStartBase(wall));
    bounds_.add(wallEndTop(wall));
  }
}

void FacadeModule::removePiece(uint64_t key) {
  if (FacadeWalls* current = currentWalls()) current->removePiece(key);
}

void FacadeModule::setColorShader(std::span<const uint32_t> fragment_spirv,
                                  std::span<const uint32_t> grammar_for_bin) {
  color_spirv_.assign(fragment_spirv.begin(), fragment_spirv.end());
  grammar_for_bin_.assign(grammar_for_bin.begin(), grammar_for_bin.end());
  if (FacadeWalls* current = currentWalls()) current->setColorShader(color_spirv_, grammar_for_bin_);
}

void FacadeModule::setProxyShader(std::span<const uint32_t> fragment_spirv, float depth_m,
                                  float lod_m) {
  proxy_spirv_.assign(fragment_spirv.begin(), fragment_spirv.end());
  proxy_depth_m_ = depth_m;
  proxy_lod_m_ = lod_m;
  if (FacadeWalls* current = currentWalls()) current->setProxyShader(proxy_spirv_, depth_m, lod_m);
}

void FacadeModule::setSignAtlas(const ImageRgba8& atlas) {
  sign_atlas_ = atlas;
  if (FacadeWalls* current = currentWalls()) current->setSignAtlas(atlas);
}

void FacadeModule::setDetailAssets(std::span<const DetailMesh* const> assets) {
  detail_assets_.clear();
  for (const DetailMesh* a : assets) detail_assets_.push_back(a ? *a : DetailMesh{});
  applyDetailAssets();
}

void FacadeModule::applyDetailAssets() {
  if (empty()) return;
  std::vector<const DetailMesh*> meshes;
  for (const DetailMesh& m : detail_assets_) meshes.push_back(m.indices.empty() ? nullptr : &m);
  currentWalls()->setDetailAssets(meshes);
}

std::vector<uint8_t> FacadeModule::bakedDetailAsset(uint32_t id) {
  FacadeWalls* current = currentWalls();
  return current ? current->bakedDetailAsset(id) : std::vector<uint8_t>{};
}

}  // namespace polis
