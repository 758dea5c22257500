// The committed facade detail assets (assets/facade/): fresh from the generator, loadable,
// closed outward-facing solids inside their cell, within their triangle budgets.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <tuple>

#include "city/facade_asset_generator.hpp"
#include "grammar/library.hpp"
#include "grammar/terminal_info.hpp"
#include "mesh_checks.hpp"

namespace polis {
namespace {

using grammar::Material;

const std::filesystem::path kFolder = std::filesystem::path(POLIS_SOURCE_DIR) / "assets/facade";

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

CityMesh asCityMesh(const FacadeAssetMesh& mesh) {
  CityMesh out;
  for (const FacadeAssetVertex& v : mesh.vertices)
    out.vertices.push_back({v.position, v.normal, glm::vec3(1), glm::vec2(-1), 0});
  out.indices = mesh.indices;
  return out;
}

// Signed volume of each connected solid (triangles joined through equal positions; the
// generator snaps corners, so copies of a corner are bit-equal).
std::vector<double> componentVolumes(const FacadeAssetMesh& mesh) {
  std::map<std::tuple<float, float, float>, uint32_t> ids;
  std::vector<uint32_t> corner(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const glm::vec3 p = mesh.vertices[i].position;
    corner[i] = ids.emplace(std::make_tuple(p.x, p.y, p.z), static_cast<uint32_t>(ids.size())).first->second;
  }
  std::vector<uint32_t> parent(ids.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto root = [&](uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
    for (int k = 1; k < 3; ++k)
      parent[root(corner[mesh.indices[i]])] = root(corner[mesh.indices[i + k]]);
  std::map<uint32_t, double> volume;
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const glm::dvec3 a(mesh.vertices[mesh.indices[i]].position);
    const glm::dvec3 b(mesh.vertices[mesh.indices[i + 1]].position);
    const glm::dvec3 c(mesh.vertices[mesh.indices[i + 2]].position);
    volume[root(corner[mesh.indices[i]])] += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  std::vector<double> out;
  for (const auto& [id, v] : volume) out.push_back(v);
  return out;
}

std::set<uint32_t> materialsOf(const FacadeAssetMesh& mesh) {
  std::set<uint32_t> out;
  for (const FacadeAssetVertex& v : mesh.vertices) out.insert(v.material);
  return out;
}

bool uses(const FacadeAssetMesh& mesh, Material m) {
  return materialsOf(mesh).count(static_cast<uint32_t>(m)) > 0;
}

TEST(FacadeAssets, CommittedFilesAreTheGeneratorOutput) {
  std::set<std::string> generated;
  for (const GeneratedAssetFile& file : generateFacadeAssetFiles()) {
    generated.insert(file.name);
    const std::filesystem::path path = kFolder / file.name;
    ASSERT_TRUE(std::filesystem::exists(path)) << path << " is missing: run polis assets facades --out assets/facade";
    EXPECT_TRUE(readText(path) == file.text)
        << path << " differs from the generator: run polis assets facades --out assets/facade";
  }
  for (const auto& entry : std::filesystem::directory_iterator(kFolder))
    if (entry.path().extension() == ".gltf")
      EXPECT_TRUE(generated.count(entry.path().filename().string())) << entry.path() << " is not generated";
}

TEST(FacadeAssets, CatalogueCoversTheGrammarAssets) {
  std::vector<std::string> names;
  for (const FacadeAssetEntry& e : defaultFacadeAssetEntries()) names.push_back(e.name);
  EXPECT_EQ(names, grammar::CompileOptions::defaultAssets());
  EXPECT_FALSE(buildFacadeAssetMesh("gargoyle"));
}

TEST(FacadeAssets, EveryCommittedAssetLoadsAsGenerated) {
  Diagnostics diagnostics;
  const FacadeAssetLibrary library = loadFacadeAssets(kFolder / "catalogue.toml", diagnostics);
  EXPECT_EQ(diagnostics.count(), 0u);
  for (const FacadeAssetEntry& e : defaultFacadeAssetEntries()) {
    const FacadeAsset* asset = library.find(e.name);
    ASSERT_TRUE(asset) << e.name;
    EXPECT_EQ(asset->entry.file, e.file);
    EXPECT_EQ(asset->entry.anchor, e.anchor) << e.name;
    EXPECT_EQ(asset->entry.nominal_size_m, e.nominal_size_m) << e.name;
    EXPECT_EQ(asset->entry.lod_distance_m, e.lod_distance_m) << e.name;
    const FacadeAssetMesh built = *buildFacadeAssetMesh(e.name);
    ASSERT_EQ(asset->mesh.vertices.size(), built.vertices.size()) << e.name;
    EXPECT_EQ(asset->mesh.indices, built.indices) << e.name;
    for (std::size_t i = 0; i < built.vertices.size(); ++i) {
      EXPECT_EQ(asset->mesh.vertices[i].position, built.vertices[i].position) << e.name << " " << i;
      EXPECT_EQ(asset->mesh.vertices[i].material, built.vertices[i].material) << e.name << " " << i;
    }
  }
}

TEST(FacadeAssets, ClosedOutwardSolidsInsideTheCell) {
  for (const FacadeAssetEntry& e : defaultFacadeAssetEntries()) {
    const FacadeAssetMesh mesh = *buildFacadeAssetMesh(e.name);
    const CityMesh city = asCityMesh(mesh);
    const test::MeshReport r = test::checkTriangles(city, 0, static_cast<uint32_t>(city.indices.size()));
    EXPECT_EQ(r.open_edges, 0u) << e.name;
    EXPECT_EQ(r.inverted, 0u) << e.name;
    EXPECT_EQ(r.non_finite, 0u) << e.name;
    for (double v : componentVolumes(mesh)) EXPECT_GT(v, 0) << e.name << ": a solid faces inwards";
    EXPECT_GE(mesh.bounds_min.x, 0.0f) << e.name;
    EXPECT_GE(mesh.bounds_min.y, 0.0f) << e.name;
    EXPECT_LE(mesh.bounds_max.x, 1.0f) << e.name;
    EXPECT_LE(mesh.bounds_max.y, 1.0f) << e.name;
    // Recesses stay within a wall's thickness; only balconies reach far out.
    EXPECT_GE(mesh.bounds_min.z, -0.35f) << e.name;
    EXPECT_LE(mesh.bounds_max.z, e.name == "balcony" ? 0.9f : 0.4f) << e.name;
    for (uint32_t m : materialsOf(mesh)) EXPECT_LT(m, grammar::kMaterialCount) << e.name;
  }
}

TEST(FacadeAssets, TriangleBudgets) {
  for (const FacadeAssetEntry& e : defaultFacadeAssetEntries()) {
    const std::size_t triangles = buildFacadeAssetMesh(e.name)->indices.size() / 3;
    EXPECT_GT(triangles, 11u) << e.name;
    EXPECT_LT(triangles, 300u) << e.name;
  }
  EXPECT_LT(buildFacadeAssetMesh("cornice")->indices.size() / 3, 100u);
}

// The dimensions the facades rely on, in metres.
TEST(FacadeAssets, ShapesHaveTheirDepths) {
  const FacadeAssetMesh window = *buildFacadeAssetMesh("window");
  EXPECT_NEAR(window.bounds_min.z, -0.18f, 1e-4f);  // reveal depth
  EXPECT_NEAR(window.bounds_max.z, 0.06f, 1e-4f);  // sill nose
  for (Material m : {Material::Wall, Material::Frame, Material::Glass, Material::Stone})
    EXPECT_TRUE(uses(window, m)) << materialName(m);
  EXPECT_NEAR(buildFacadeAssetMesh("balcony")->bounds_max.z, 0.9f, 1e-4f);
  EXPECT_NEAR(buildFacadeAssetMesh("cornice")->bounds_max.z, 0.35f, 1e-4f);
  EXPECT_NEAR(buildFacadeAssetMesh("sill")->bounds_max.z, 0.06f, 1e-4f);
  EXPECT_NEAR(buildFacadeAssetMesh("pilaster")->bounds_max.z, 0.16f, 1e-4f);
  const FacadeAssetMesh sign = *buildFacadeAssetMesh("sign");
  EXPECT_TRUE(uses(sign, Material::Sign));
  EXPECT_NEAR(sign.bounds_max.z, 0.04f, 1e-4f);
  EXPECT_TRUE(uses(*buildFacadeAssetMesh("shop_window"), Material::Metal));
  EXPECT_TRUE(uses(*buildFacadeAssetMesh("door_main"), Material::Door));
  // The arched window's glass reaches higher at the centre than at the sides.
  const FacadeAssetMesh arched = *buildFacadeAssetMesh("window_arched");
  float top_centre = 0, top_side = 0;
  for (const FacadeAssetVertex& v : arched.vertices) {
    if (v.material != static_cast<uint32_t>(Material::Glass)) continue;
    if (std::abs(v.position.x - 0.5f) < 0.01f) top_centre = std::max(top_centre, v.position.y);
    if (v.position.x < 0.1f) top_side = std::max(top_side, v.position.y);
  }
  EXPECT_GT(top_centre, top_side + 0.15f);
}

}  // namespace
}  // namespace polis
