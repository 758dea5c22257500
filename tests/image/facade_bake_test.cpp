// The far LOD of the facade detail assets is the asset itself: the texture the renderer bakes
// at start-up by rendering each mesh from the front holds, texel by texel, the material group
// of the mesh's frontmost surface that a CPU ray cast through the same texel finds.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>

#include <gtest/gtest.h>

#include "scene/city_inputs.hpp"
#include "grammar/compile_diagnostics.hpp"
#include "grammar/library.hpp"
#include "importers/facade_assets.hpp"
#include "engine/modules/facade_module.hpp"
#include "engine/renderer.hpp"
#include "grammar/terminal_info.hpp"
#include "shaders/shared/facade_detail.h"

namespace polis {
namespace {

namespace fs = std::filesystem;
using grammar::Material;

// Coverage channel of a material (facade_bake.frag), -1 for the groups left uncovered.
int groupOf(uint32_t material) {
  switch (static_cast<Material>(material)) {
    case Material::Frame: return 0;
    case Material::Wood:
    case Material::Door: return 1;
    case Material::Stone:
    case Material::Concrete: return 2;
    case Material::Metal: return 3;
    default: return -1;
  }
}

// The material of the triangle furthest out of the wall under asset point (x, y).
std::optional<uint32_t> frontmostMaterial(const FacadeAssetMesh& mesh, float x, float y) {
  float best = -std::numeric_limits<float>::max();
  std::optional<uint32_t> material;
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const auto& a = mesh.vertices[mesh.indices[i]];
    const auto& b = mesh.vertices[mesh.indices[i + 1]];
    const auto& c = mesh.vertices[mesh.indices[i + 2]];
    const float d = (b.position.y - c.position.y) * (a.position.x - c.position.x) +
                    (c.position.x - b.position.x) * (a.position.y - c.position.y);
    if (std::abs(d) < 1e-12f) continue;  // edge-on from the front
    const float l0 = ((b.position.y - c.position.y) * (x - c.position.x) +
                      (c.position.x - b.position.x) * (y - c.position.y)) / d;
    const float l1 = ((c.position.y - a.position.y) * (x - c.position.x) +
                      (a.position.x - c.position.x) * (y - c.position.y)) / d;
    const float l2 = 1 - l0 - l1;
    if (l0 < 0 || l1 < 0 || l2 < 0) continue;
    const float z = l0 * a.position.z + l1 * b.position.z + l2 * c.position.z;
    if (z > best) {
      best = z;
      material = a.material;
    }
  }
  return material;
}

TEST(FacadeBake, BakedFarLodIsTheMeshSeenFromTheFront) {
  const auto library = grammar::loadLibrary({fs::path(POLIS_SOURCE_DIR) / "grammar" / "library"});
  ASSERT_TRUE(library.ok) << grammar::formatDiagnostics(library.diagnostics);
  Diagnostics diagnostics;
  const FacadeAssetLibrary assets = loadFacadeAssets(
      fs::path(POLIS_SOURCE_DIR) / "assets" / "facade" / "catalogue.toml", diagnostics);
  std::vector<const FacadeAssetMesh*> meshes;
  std::vector<DetailMesh> details;
  for (const std::string& name : library.library.assets) {
    const FacadeAsset* a = assets.find(name);
    meshes.push_back(a ? &a->mesh : nullptr);
    details.push_back(a ? detailMesh(a->mesh) : DetailMesh{});
  }
  std::vector<const DetailMesh*> detail_meshes;
  for (const DetailMesh& d : details) detail_meshes.push_back(d.indices.empty() ? nullptr : &d);
  auto renderer = Renderer::create({.validate = true, .gpu_name = {}});
  beginBuildings(*renderer);
  renderer->module<FacadeModule>().setDetailAssets(detail_meshes);
  const uint32_t size = gpu::kDetailBakeSize;
  std::size_t checked_assets = 0;
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    if (!meshes[i]) continue;
    const std::vector<uint8_t> baked = renderer->module<FacadeModule>().bakedDetailAsset(uint32_t(i + 1));
    ASSERT_EQ(baked.size(), std::size_t(size) * size * 4);
    std::size_t agree = 0, covered = 0;
    for (uint32_t row = 0; row < size; ++row)
      for (uint32_t col = 0; col < size; ++col) {
        const float x = (col + 0.5f) / size, y = 1.0f - (row + 0.5f) / size;
        const auto material = frontmostMaterial(*meshes[i], x, y);
        const int group = material ? groupOf(*material) : -1;
        const uint8_t* t = &baked[(std::size_t(row) * size + col) * 4];
        int baked_group = -1;
        for (int c = 0; c < 4; ++c)
          if (t[c] > 127) baked_group = c;
        agree += baked_group == group;
        covered += group >= 0;
      }
    const double share = double(agree) / (size * size);
    std::printf("%s: %.2f%% of texels agree, %.1f%% covered\n", library.library.assets[i].c_str(),
                share * 100, 100.0 * covered / (size * size));
    // Texels on a triangle's edge may round either way.
    EXPECT_GT(share, 0.97) << library.library.assets[i];
    ++checked_assets;
  }
  EXPECT_GE(checked_assets, 8u);
  EXPECT_EQ(renderer->validationMessageCount(), 0u);
}

}  // namespace
}  // namespace polis
