#include "importers/gltf_model.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <glm/common.hpp>
#include <glm/vector_relational.hpp>

namespace polis {
namespace {

const std::filesystem::path kModels =
    std::filesystem::path(POLIS_SOURCE_DIR) / "../shared/data/models/kenney-cc0/retro_urban_kit";

// Kenney's trees are alpha-blended picture cards: loaded, but flagged.
TEST(GltfModel, FlagsAlphaCardTrees) {
  const auto file = kModels / "tree-large.glb";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no " << file;
  Diagnostics diagnostics;
  const auto mesh = loadGltfModel(file, diagnostics);
  ASSERT_TRUE(mesh);
  EXPECT_TRUE(mesh->uses_alpha);
  EXPECT_EQ(mesh->indices.size() % 3, 0u);
}

// The park tree's planter is solid geometry with palette textures (tiles, dirt).
TEST(GltfModel, LoadsKenneyModelWithPaletteColours) {
  const auto file = kModels / "tree-park-large.glb";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no " << file;
  Diagnostics diagnostics;
  auto mesh = loadGltfModel(file, diagnostics);
  ASSERT_TRUE(mesh) << diagnostics.count();
  EXPECT_EQ(diagnostics.count(), 0u);
  EXPECT_GT(mesh->indices.size(), 36u);
  EXPECT_EQ(mesh->indices.size() % 3, 0u);
  EXPECT_EQ(mesh->normals.size(), mesh->positions.size());
  EXPECT_EQ(mesh->colours.size(), mesh->positions.size());
  // Kenney's kits are about one unit tall.
  const glm::vec3 size = mesh->bounds_max - mesh->bounds_min;
  EXPECT_GT(size.y, 0.2f);
  EXPECT_LT(size.y, 10.0f);
  bool varied = false;
  for (const glm::vec3& c : mesh->colours) {
    EXPECT_TRUE(c.r >= 0 && c.r <= 1 && c.g >= 0 && c.g <= 1 && c.b >= 0 && c.b <= 1);
    if (glm::any(glm::greaterThan(glm::abs(c - mesh->colours.front()), glm::vec3(0.02f))))
      varied = true;
  }
  EXPECT_TRUE(varied) << "palette texture not sampled: every vertex has the same colour";

  normalizeModelUpright(*mesh);
  EXPECT_NEAR(mesh->bounds_min.z, 0.0f, 1e-5);
  EXPECT_NEAR(mesh->bounds_max.z, 1.0f, 1e-5);
  for (uint32_t i : mesh->indices) ASSERT_LT(i, mesh->positions.size());
}

TEST(GltfModel, MissingOrBadFileWarns) {
  Diagnostics diagnostics;
  EXPECT_FALSE(loadGltfModel("/nonexistent/tree.glb", diagnostics));
  const auto bad = std::filesystem::temp_directory_path() / "polis_bad_model.glb";
  std::ofstream(bad) << "not a glb";
  EXPECT_FALSE(loadGltfModel(bad, diagnostics));
  std::filesystem::remove(bad);
  EXPECT_EQ(diagnostics.count("bad-model"), 2u);
}

// One triangle: 3 float positions in a base64 buffer (36 bytes), with `attributes` and the
// accessor and view lists given, to point them at things that do not exist.
std::filesystem::path writeTriangle(const std::string& name, const std::string& primitives,
                                    const std::string& accessors, const std::string& views) {
  // 0,0,0  1,0,0  0,1,0 as little-endian floats.
  const std::string buffer =
      "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA";
  const auto file = std::filesystem::temp_directory_path() / name;
  std::ofstream(file) << R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
                      << R"("meshes":[{"primitives":[)" << primitives << "]}],"
                      << R"("accessors":[)" << accessors << "],"
                      << R"("bufferViews":[)" << views << "],"
                      << R"("buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)"
                      << buffer << R"("}]})";
  return file;
}

constexpr const char* kGoodAccessor =
    R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]})";
constexpr const char* kGoodView = R"({"buffer":0,"byteLength":36})";

TEST(GltfModel, DanglingReferencesSkipThePrimitiveWithAWarning) {
  struct Case {
    const char* what;
    std::string primitives, accessors, views;
    const char* expected;
  };
  const Case cases[] = {
      {"position accessor", R"({"attributes":{"POSITION":7}})", kGoodAccessor, kGoodView,
       "POSITION accessor 7 does not exist"},
      {"normal accessor", R"({"attributes":{"POSITION":0,"NORMAL":-2}})", kGoodAccessor, kGoodView,
       "NORMAL accessor -2 does not exist"},
      {"buffer view",
       R"({"attributes":{"POSITION":0}})",
       R"({"bufferView":3,"componentType":5126,"count":3,"type":"VEC3"})", kGoodView,
       "names buffer view 3"},
      {"buffer", R"({"attributes":{"POSITION":0}})", kGoodAccessor,
       R"({"buffer":4,"byteLength":36})", "names buffer 4"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const auto file = writeTriangle("polis_dangling.gltf", c.primitives, c.accessors, c.views);
    Diagnostics diagnostics;
    EXPECT_FALSE(loadGltfModel(file, diagnostics));  // no other primitive: no triangles
    const auto all = diagnostics.all();
    ASSERT_FALSE(all.empty());
    bool named = false;
    for (const Diagnostic& d : all) named = named || d.message.find(c.expected) != std::string::npos;
    EXPECT_TRUE(named) << all.front().message;
    std::filesystem::remove(file);
  }
}

TEST(GltfModel, TheGoodPrimitivesOfAModelStillLoad) {
  const auto file = writeTriangle("polis_half_bad.gltf",
                                  R"({"attributes":{"POSITION":0}},{"attributes":{"POSITION":9}})",
                                  kGoodAccessor, kGoodView);
  Diagnostics diagnostics;
  const auto mesh = loadGltfModel(file, diagnostics);
  ASSERT_TRUE(mesh);
  EXPECT_EQ(mesh->indices.size(), 3u);
  EXPECT_EQ(diagnostics.count("bad-model"), 1u);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace polis
