// The furniture glTF files committed in assets/furniture/ are the generator's output, load with
// the glTF loader the renderer uses and give the built-in meshes back.
#include "city/furniture_assets.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "city/furniture_catalogue.hpp"
#include "city/furniture_mesh.hpp"
#include "importers/gltf_model.hpp"

namespace polis {
namespace {

const std::filesystem::path kFolder = std::filesystem::path(POLIS_SOURCE_DIR) / "assets/furniture";

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(FurnitureAssets, CommittedFilesEqualTheGenerator) {
  const std::vector<GeneratedAssetFile> files = generateFurnitureAssetFiles();
  ASSERT_EQ(files.size(), kAuthoredFurnitureKinds.size());
  for (const GeneratedAssetFile& file : files) {
    ASSERT_TRUE(std::filesystem::exists(kFolder / file.name)) << file.name;
    EXPECT_TRUE(readFile(kFolder / file.name) == file.text)
        << file.name << " differs from the generator: run polis assets furniture --out "
        << "assets/furniture";
  }
  // Deterministic: a second run gives the same bytes.
  const std::vector<GeneratedAssetFile> again = generateFurnitureAssetFiles();
  for (std::size_t i = 0; i < files.size(); ++i) EXPECT_EQ(files[i].text, again[i].text);
}

// Sorted corners (position, normal, colour) of every triangle: the mesh up to vertex order.
// Rounded to 1e-4 first, so last-bit differences (the loader renormalises normals) cannot
// reorder corners that share a position.
std::vector<std::array<float, 9>> corners(const std::vector<glm::vec3>& p,
                                          const std::vector<glm::vec3>& n,
                                          const std::vector<glm::vec3>& c,
                                          const std::vector<uint32_t>& indices) {
  std::vector<std::array<float, 9>> out;
  auto q = [](float v) { return std::round(v * 1e4f) / 1e4f; };
  for (uint32_t i : indices)
    out.push_back({q(p[i].x), q(p[i].y), q(p[i].z), q(n[i].x), q(n[i].y), q(n[i].z), q(c[i].x),
                   q(c[i].y), q(c[i].z)});
  std::sort(out.begin(), out.end());
  return out;
}

TEST(FurnitureAssets, LoadBackAsTheBuiltInMeshes) {
  for (FurnitureKind kind : kAuthoredFurnitureKinds) {
    const std::string name = furnitureAssetFileName(kind);
    Diagnostics diagnostics;
    std::optional<ModelMesh> mesh = loadGltfModel(kFolder / name, diagnostics);
    ASSERT_TRUE(mesh) << name;
    EXPECT_EQ(diagnostics.count(), 0u) << name;
    EXPECT_FALSE(mesh->uses_alpha) << name;
    normalizeModelUpright(*mesh);
    const PropMesh built = buildFurnitureMesh(kind);
    ASSERT_EQ(mesh->indices.size(), built.indices.size()) << name;
    // Normalising re-centres the base, so compare against the built-in mesh re-centred alike.
    ModelMesh reference;
    for (const CityVertex& v : built.vertices) {
      reference.positions.push_back({v.position.x, v.position.z, -v.position.y});
      reference.normals.push_back({v.normal.x, v.normal.z, -v.normal.y});
      reference.colours.push_back(v.colour);
    }
    reference.indices = built.indices;
    normalizeModelUpright(reference);
    const auto got = corners(mesh->positions, mesh->normals, mesh->colours, mesh->indices);
    const auto want =
        corners(reference.positions, reference.normals, reference.colours, reference.indices);
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i)
      for (int k = 0; k < 9; ++k) ASSERT_NEAR(got[i][k], want[i][k], 2e-4f) << name << " " << i;
  }
}

// The catalogue names the committed files, so renders use them rather than the fallback.
TEST(FurnitureAssets, CatalogueNamesTheCommittedFiles) {
  Diagnostics diagnostics;
  const FurnitureCatalogue catalogue =
      loadFurnitureCatalogue(kFolder / "catalogue.toml", diagnostics);
  EXPECT_EQ(diagnostics.count(), 0u);
  for (FurnitureKind kind : kAuthoredFurnitureKinds)
    EXPECT_EQ(catalogue.models[static_cast<std::size_t>(kind)],
              "assets/furniture/" + furnitureAssetFileName(kind));
}

}  // namespace
}  // namespace polis
