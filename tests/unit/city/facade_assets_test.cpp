// The committed facade detail assets (assets/facade/): fresh from the generator, loadable,
// closed outward-facing solids inside their cell, within their triangle budgets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <tuple>

#include "city/facade_asset_builder.hpp"
#include "city/facade_asset_generator.hpp"
#include "grammar/library.hpp"
#include "grammar/terminal_info.hpp"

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

// Closedness as in tests/unit/city/mesh_checks.hpp, welding by exact position: the
// generator snaps every corner to a grid, so copies of a corner are bit-equal.
struct SolidReport {
  std::size_t open_edges = 0;  // directed edges without exactly one opposite partner
  std::size_t inverted = 0;    // triangles whose winding disagrees with their vertex normals
  std::size_t non_finite = 0;
};

SolidReport checkSolid(const FacadeAssetMesh& mesh) {
  SolidReport r;
  std::map<std::tuple<float, float, float>, uint32_t> ids;
  auto id = [&](uint32_t v) {
    const glm::vec3 p = mesh.vertices[v].position;
    return ids.emplace(std::make_tuple(p.x, p.y, p.z), static_cast<uint32_t>(ids.size()))
        .first->second;
  };
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const uint32_t v[3] = {mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]};
    const glm::vec3 a = mesh.vertices[v[0]].position, b = mesh.vertices[v[1]].position,
                    c = mesh.vertices[v[2]].position;
    const glm::vec3 face = glm::cross(b - a, c - a);
    for (uint32_t k : v) {
      const glm::vec3 n = mesh.vertices[k].normal, p = mesh.vertices[k].position;
      if (!std::isfinite(p.x + p.y + p.z + n.x + n.y + n.z)) ++r.non_finite;
    }
    for (uint32_t k : v)
      if (glm::dot(face, mesh.vertices[k].normal) <= 0) {
        ++r.inverted;
        break;
      }
    const uint32_t w[3] = {id(v[0]), id(v[1]), id(v[2])};
    for (int e = 0; e < 3; ++e) ++directed[{w[e], w[(e + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    const auto opposite = directed.find({edge.second, edge.first});
    if (count != 1 || opposite == directed.end() || opposite->second != 1) ++r.open_edges;
  }
  return r;
}

// Signed volume of each connected solid (triangles joined through equal positions; the
// generator snaps corners, so copies of a corner are bit-equal).
std::vector<double> componentVolumes(const FacadeAssetMesh& mesh) {
  std::map<std::tuple<float, float, float>, uint32_t> ids;
  std::vector<uint32_t> corner(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const glm::vec3 p = mesh.vertices[i].position;
    corner[i] = ids.emplace(std::make_tuple(p.x, p.y, p.z), static_cast<uint32_t>(ids.size()))
                    .first->second;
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
    ASSERT_TRUE(std::filesystem::exists(path))
        << path << " is missing: run polis assets facades --out assets/facade";
    EXPECT_TRUE(readText(path) == file.text)
        << path << " differs from the generator: run polis assets facades --out assets/facade";
  }
  for (const auto& entry : std::filesystem::directory_iterator(kFolder)) {
    if (entry.path().extension() != ".gltf") continue;
    EXPECT_TRUE(generated.count(entry.path().filename().string()))
        << entry.path() << " is not generated";
  }
}

// The closedness check itself: a box passes, a box missing a triangle or with one flipped fails.
TEST(FacadeAssets, SolidCheckCatchesHolesAndFlips) {
  AssetMeshBuilder builder({1, 1});
  builder.box({0.1f, 0.1f, 0}, {0.9f, 0.9f, 0.1f}, Material::Stone);
  const FacadeAssetMesh box = builder.finish();
  EXPECT_EQ(checkSolid(box).open_edges, 0u);
  EXPECT_EQ(checkSolid(box).inverted, 0u);
  FacadeAssetMesh holed = box;
  holed.indices.resize(holed.indices.size() - 3);
  EXPECT_GT(checkSolid(holed).open_edges, 0u);
  FacadeAssetMesh flipped = box;
  std::swap(flipped.indices[1], flipped.indices[2]);
  EXPECT_GT(checkSolid(flipped).open_edges, 0u);
  EXPECT_EQ(checkSolid(flipped).inverted, 1u);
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
    const SolidReport r = checkSolid(mesh);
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
  EXPECT_NEAR(window.bounds_max.z, 0.06f, 1e-4f);   // sill nose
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
