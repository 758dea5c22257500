// Facade asset glTF round trip and the loader's tolerance of bad catalogues and files.
#include "importers/facade_assets.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace polis {
namespace {

// A unit-cell box from the wall plane 0.1 m out, its front face in material 5 (glass).
FacadeAssetMesh boxMesh() {
  FacadeAssetMesh mesh;
  const glm::vec3 lo(0.1f, 0.2f, 0), hi(0.9f, 0.8f, 0.1f);
  auto quad = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec3 n, uint32_t m) {
    const auto base = static_cast<uint32_t>(mesh.vertices.size());
    for (glm::vec3 p : {a, b, c, d}) mesh.vertices.push_back({p, n, m});
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  };
  quad({lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}, {0, 0, 1},
       5);
  quad({lo.x, lo.y, lo.z}, {lo.x, hi.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, lo.y, lo.z}, {0, 0, -1},
       3);
  quad({lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {lo.x, lo.y, hi.z}, {0, -1, 0},
       3);
  quad({lo.x, hi.y, lo.z}, {lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}, {hi.x, hi.y, lo.z}, {0, 1, 0},
       3);
  quad({lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z}, {lo.x, hi.y, hi.z}, {lo.x, hi.y, lo.z}, {-1, 0, 0},
       3);
  quad({hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z}, {hi.x, lo.y, hi.z}, {1, 0, 0},
       3);
  mesh.bounds_min = lo;
  mesh.bounds_max = hi;
  return mesh;
}

class FacadeAssetFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = std::filesystem::temp_directory_path() /
            ("polis_facade_assets_" +
             std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(m_dir);
  }
  void TearDown() override { std::filesystem::remove_all(m_dir); }
  std::filesystem::path write(const std::string& name, const std::string& text) {
    std::ofstream(m_dir / name, std::ios::binary) << text;
    return m_dir / name;
  }
  std::filesystem::path m_dir;
};

TEST_F(FacadeAssetFiles, GltfRoundTripKeepsPositionsNormalsAndMaterials) {
  const FacadeAssetMesh mesh = boxMesh();
  const std::string text = facadeAssetGltf(mesh, "box");
  EXPECT_EQ(text, facadeAssetGltf(mesh, "box"));  // deterministic
  EXPECT_NE(text.find("data:application/octet-stream;base64,"), std::string::npos);
  EXPECT_NE(text.find("_MATERIAL"), std::string::npos);
  Diagnostics diagnostics;
  const auto loaded = loadFacadeAssetGltf(write("box.gltf", text), diagnostics);
  ASSERT_TRUE(loaded);
  EXPECT_EQ(diagnostics.count(), 0u);
  EXPECT_EQ(loaded->indices, mesh.indices);
  ASSERT_EQ(loaded->vertices.size(), mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    EXPECT_EQ(loaded->vertices[i].position, mesh.vertices[i].position);
    EXPECT_EQ(loaded->vertices[i].normal, mesh.vertices[i].normal);
    EXPECT_EQ(loaded->vertices[i].material, mesh.vertices[i].material);
  }
  EXPECT_EQ(loaded->bounds_min, mesh.bounds_min);
  EXPECT_EQ(loaded->bounds_max, mesh.bounds_max);
}

TEST_F(FacadeAssetFiles, MissingCatalogueWarnsAndGivesNoAssets) {
  Diagnostics diagnostics;
  const FacadeAssetLibrary library = loadFacadeAssets(m_dir / "nope.toml", diagnostics);
  EXPECT_TRUE(library.assets.empty());
  ASSERT_EQ(diagnostics.count("bad-asset"), 1u);
  EXPECT_NE(diagnostics.all()[0].where.find("nope.toml"), std::string::npos);
}

TEST_F(FacadeAssetFiles, UnparsableCatalogueNamesLineAndColumn) {
  Diagnostics diagnostics;
  const auto library =
      loadFacadeAssets(write("catalogue.toml", "[window]\nfile = \"window.gltf\n"), diagnostics);
  EXPECT_TRUE(library.assets.empty());
  ASSERT_EQ(diagnostics.count("bad-asset"), 1u);
  EXPECT_NE(diagnostics.all()[0].where.find("catalogue.toml:2:"), std::string::npos)
      << diagnostics.all()[0].where;
}

TEST_F(FacadeAssetFiles, BadFilesAreLeftOutAndTheRestLoads) {
  const std::string good = facadeAssetGltf(boxMesh(), "box");
  write("good.gltf", good);
  write("truncated.gltf", good.substr(0, good.size() / 2));
  write("garbage.glb", std::string("\x01\x02not a glb at all", 18));
  FacadeAssetMesh outside = boxMesh();
  outside.vertices[0].position.x = 1.5f;
  write("outside.gltf", facadeAssetGltf(outside, "outside"));
  FacadeAssetMesh bad_material = boxMesh();
  bad_material.vertices[2].material = 99;
  write("material.gltf", facadeAssetGltf(bad_material, "material"));
  const auto catalogue =
      write("catalogue.toml",
            "scalar = 3\n"
            "[good]\nfile = \"good.gltf\"\nanchor = \"sideways\"\nlod_distance_m = -3\n"
            "[missing]\nfile = \"missing.gltf\"\n"
            "[truncated]\nfile = \"truncated.gltf\"\n"
            "[garbage]\nfile = \"garbage.glb\"\n"
            "[outside]\nfile = \"outside.gltf\"\n"
            "[material]\nfile = \"material.gltf\"\n"
            "[nofile]\nanchor = \"top\"\n");
  Diagnostics diagnostics;
  const FacadeAssetLibrary library = loadFacadeAssets(catalogue, diagnostics);
  ASSERT_EQ(library.assets.size(), 1u);
  const FacadeAsset* good_asset = library.find("good");
  ASSERT_TRUE(good_asset);
  EXPECT_EQ(good_asset->entry.anchor, AssetAnchor::Stretch);
  EXPECT_EQ(good_asset->entry.lod_distance_m, 60.0f);
  EXPECT_EQ(good_asset->mesh.indices.size(), 36u);
  for (const char* absent : {"missing", "truncated", "garbage", "outside", "material", "nofile"})
    EXPECT_FALSE(library.find(absent)) << absent;
  // anchor, lod, five bad files, no file, one non-table key.
  EXPECT_EQ(diagnostics.count("bad-asset"), 9u);
  auto mentioned = [&](const std::string& text) {
    for (const Diagnostic& d : diagnostics.all())
      if (d.where.find(text) != std::string::npos || d.message.find(text) != std::string::npos)
        return true;
    return false;
  };
  for (const char* file :
       {"missing.gltf", "truncated.gltf", "garbage.glb", "outside.gltf", "material.gltf"})
    EXPECT_TRUE(mentioned(file)) << file;
  EXPECT_TRUE(mentioned("'nofile'"));
  EXPECT_TRUE(mentioned("leaves the cell"));
}

TEST(FacadeAssetCatalogue, WrittenCatalogueReadsBack) {
  FacadeAssetEntry e;
  e.name = "cornice";
  e.file = "cornice.gltf";
  e.anchor = AssetAnchor::Top;
  e.nominal_size_m = {1.0f, 0.45f};
  e.lod_distance_m = 150;
  const std::string text = facadeAssetCatalogueToml({e});
  EXPECT_NE(text.find("nominal_size_m = [1.0, 0.45]"), std::string::npos) << text;
  EXPECT_NE(text.find("anchor = \"top\""), std::string::npos) << text;
  AssetAnchor anchor;
  EXPECT_TRUE(assetAnchorFromName("bottom", anchor));
  EXPECT_EQ(anchor, AssetAnchor::Bottom);
  EXPECT_FALSE(assetAnchorFromName("middle", anchor));
}

}  // namespace
}  // namespace polis
