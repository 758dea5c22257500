// Renders hand-written scenes and Aachen on the Vulkan device (lavapipe in CI) with validation
// on, and compares them with golden PNGs.
#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "scene/city_inputs.hpp"
#include "scene/data_paths.hpp"
#include "apps/image_output.hpp"
#include "scene/session.hpp"
#include "golden.hpp"

namespace polis {
namespace {

namespace fs = std::filesystem;

std::string scenePath(const std::string& name) {
  return (fs::path(POLIS_TEST_DATA_DIR) / "scenes" / (name + ".toml")).string();
}

struct Rendered {
  std::unique_ptr<Session> session;
  FrameResult frame;
  uint32_t validation_messages = 0;
};

Rendered renderScene(const SourceArgs& source, uint32_t width, uint32_t height, bool prepass = true,
                     bool statistics = false) {
  Rendered r;
  int exit_code = 0;
  r.session = openSession(source, exit_code);
  EXPECT_TRUE(r.session) << "exit code " << exit_code;
  if (!r.session) return r;
  auto camera = resolveCamera(source, *r.session);
  EXPECT_TRUE(camera);
  if (!camera) return r;
  auto renderer = Renderer::create({.validate = true, .gpu_name = {}});
  uploadCity(*renderer, r.session->city);
  FrameOptions options;
  options.width = width;
  options.height = height;
  options.prepass = prepass;
  options.pipeline_statistics = statistics;
  r.frame = renderer->render(*camera, options);
  r.validation_messages = renderer->validationMessageCount();
  return r;
}

// One scene loaded once, one view rendered with and without the prepass, statistics on.
struct PrepassComparison {
  FrameResult with, without;
  uint32_t validation_messages = 0;
  bool ok = false;
};

PrepassComparison renderWithAndWithoutPrepass(const SourceArgs& source, uint32_t width,
                                              uint32_t height) {
  PrepassComparison c;
  int exit_code = 0;
  auto session = openSession(source, exit_code);
  EXPECT_TRUE(session) << "exit code " << exit_code;
  if (!session) return c;
  auto camera = resolveCamera(source, *session);
  EXPECT_TRUE(camera);
  if (!camera) return c;
  auto renderer = Renderer::create({.validate = true, .gpu_name = {}});
  uploadCity(*renderer, session->city);
  FrameOptions options;
  options.width = width;
  options.height = height;
  options.pipeline_statistics = true;
  c.with = renderer->render(*camera, options);
  options.prepass = false;
  c.without = renderer->render(*camera, options);
  c.validation_messages = renderer->validationMessageCount();
  c.ok = true;
  return c;
}

void expectGolden(const std::string& name, Rendered& r) {
  ASSERT_EQ(r.validation_messages, 0u) << "Vulkan validation reported messages";
  ASSERT_EQ(r.frame.rgba.size(), size_t(r.frame.width) * r.frame.height * 4);
  stampAttribution(r.frame.rgba, r.frame.width, r.frame.height, kOsmAttribution);
  auto result = test::compareWithGolden(name, r.frame.rgba, r.frame.width, r.frame.height);
  EXPECT_TRUE(result.ok) << result.message;
  std::printf("%s\n", result.message.c_str());
}

TEST(ImageRender, RoofGalleryBirdsEye) {
  Rendered r = renderScene({.scene = scenePath("roof_gallery"), .view = "birdseye"}, 384, 288);
  ASSERT_TRUE(r.session);
  EXPECT_EQ(r.session->city.mesh.buildings.size(), 14u);
  EXPECT_EQ(r.session->city.stats.unknown_roof_shapes, 0u);
  EXPECT_EQ(r.session->city.stats.roof_fallbacks, 0u);
  expectGolden("roof_gallery_birdseye", r);
}

TEST(ImageRender, RoofGallerySide) {
  Rendered r = renderScene({.scene = scenePath("roof_gallery"), .view = "side"}, 384, 288);
  ASSERT_TRUE(r.session);
  expectGolden("roof_gallery_side", r);
}

TEST(ImageRender, BlockWithCourtyardPartsAndColours) {
  Rendered r = renderScene({.scene = scenePath("block")}, 384, 288);
  ASSERT_TRUE(r.session);
  // The church outline is replaced by its two parts; the courtyard block is one multipolygon.
  EXPECT_EQ(r.session->city.import.outlines_replaced_by_parts, 1u);
  EXPECT_EQ(r.session->city.mesh.buildings.size(), 8u);
  expectGolden("block_birdseye", r);
}

// Buildings streamed into device buffers in small pieces while they are generated draw exactly
// what one upload of the finished mesh draws.
TEST(ImageRender, StreamedCityMatchesOneUpload) {
  const SourceArgs source{.scene = scenePath("block")};
  int exit_code = 0;
  auto session = openSession(source, exit_code);
  ASSERT_TRUE(session);
  const auto camera = resolveCamera(source, *session);
  ASSERT_TRUE(camera);
  FrameOptions options;
  options.width = 192;
  options.height = 144;

  auto whole = Renderer::create({.validate = true, .gpu_name = {}});
  setCity(*whole, session->city.mesh);
  const FrameResult expected = whole->render(*camera, options);

  auto streamed = Renderer::create({.validate = true, .gpu_name = {}});
  beginBuildings(*streamed);
  Diagnostics diagnostics;
  std::size_t pieces = 0;
  buildCity(session->city.import.buildings, "block", diagnostics, nullptr, nullptr,
            [&](const CityMesh& mesh, const CityMeshRange& range) {
              appendCity(*streamed, mesh, range);
              ++pieces;
            },
            2);
  const FrameResult actual = streamed->render(*camera, options);
  EXPECT_GE(pieces, 4u);
  EXPECT_EQ(actual.rgba, expected.rgba);
  EXPECT_EQ(whole->validationMessageCount() + streamed->validationMessageCount(), 0u);
}

TEST(ImageRender, BadInputWarnsPerElementAndRendersTheRest) {
  Rendered r = renderScene({.scene = scenePath("bad_input")}, 256, 192);
  ASSERT_TRUE(r.session);
  std::string all;
  for (const auto& d : r.session->diagnostics.all()) all += d.where + ": " + d.message + "\n";
  for (const char* element : {"way 2", "way 3", "way 4", "way 5", "way 6", "way 7"})
    EXPECT_NE(all.find(element), std::string::npos) << "no warning names " << element << ":\n" << all;
  EXPECT_GE(r.session->city.mesh.buildings.size(), 4u);
  expectGolden("bad_input_birdseye", r);
}

const GroundDraw* findDraw(const GroundMesh& mesh, GroundLayer layer, GroundMaterial material) {
  for (const GroundDraw& d : mesh.draws)
    if (d.layer == layer && d.material == material) return &d;
  return nullptr;
}

double shadedPerCoveredPixel(const FrameResult& frame) {
  return double(frame.color_shaded_fragments) / double(std::max<uint64_t>(frame.covered_pixels, 1));
}

// Every ground layer in one small scene: crossroads with signals, T-junction, zebra, sidewalks,
// a park with a hole (a pavilion inside), a river under a bridge, residential land use.
TEST(ImageRender, StreetsBirdsEye) {
  Rendered r = renderScene({.scene = scenePath("streets")}, 320, 240);
  ASSERT_TRUE(r.session);
  const GroundMesh& ground = r.session->city.ground;
  EXPECT_TRUE(r.session->city.terrain_chunks.empty()) << "no DEM: flat ground";
  for (auto [layer, material] : {std::pair{GroundLayer::Areas, GroundMaterial::Residential},
                                 {GroundLayer::Areas, GroundMaterial::Park},
                                 {GroundLayer::Water, GroundMaterial::Water},
                                 {GroundLayer::Roads, GroundMaterial::Asphalt},
                                 {GroundLayer::Paths, GroundMaterial::Sidewalk},
                                 {GroundLayer::Paths, GroundMaterial::Footway},
                                 {GroundLayer::Markings, GroundMaterial::MarkingWhite}}) {
    const GroundDraw* d = findDraw(ground, layer, material);
    EXPECT_TRUE(d && d->index_count > 0)
        << groundLayerName(layer) << " " << groundMaterialName(material) << " missing";
  }
  EXPECT_GE(ground.stats.crossings, 1u);
  EXPECT_EQ(ground.stats.bridges, 1u);
  EXPECT_EQ(r.session->city.mesh.buildings.size(), 6u);
  expectGolden("streets_birdseye", r);
}

// The prepass promise with ground layers in view: their rank lift is the same in the depth
// and colour pipelines, so EQUAL still matches and each covered pixel is shaded once, at eye
// height (grazing angles over every layer) and from above.
TEST(ImageRender, StreetsPrepassShadesEachCoveredPixelOnce) {
  for (const char* view : {"street", "birdseye"}) {
    const PrepassComparison c =
        renderWithAndWithoutPrepass({.scene = scenePath("streets"), .view = view}, 256, 192);
    ASSERT_TRUE(c.ok);
    ASSERT_GT(c.with.covered_pixels, 10000u);
    const double factor_with = shadedPerCoveredPixel(c.with);
    const double factor_without = shadedPerCoveredPixel(c.without);
    std::printf("streets %s 256x192: colour-pass shading per covered pixel %.3f with prepass, "
                "%.3f without\n", view, factor_with, factor_without);
    EXPECT_LE(factor_with, 1.05) << view;
    EXPECT_GE(factor_with, 0.99) << view << ": EQUAL lost pixels (lift differs between passes?)";
    EXPECT_GT(factor_without, factor_with) << view;
    EXPECT_EQ(c.validation_messages, 0u) << view;
    // Same picture either way: the lift orders the layers alike with and without a prepass.
    ASSERT_EQ(c.with.rgba.size(), c.without.rgba.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < c.with.rgba.size(); ++i)
      differing += std::abs(int(c.with.rgba[i]) - int(c.without.rgba[i])) > 24;
    EXPECT_LT(double(differing) / double(c.with.rgba.size()), 0.002) << view;
  }
}

// Mapped trees, a tree row and a wood with a clearing, drawn as instanced glTF models that stand
// on the ground at their tagged heights; the prepass still shades each covered pixel once.
TEST(ImageRender, TreesBirdsEye) {
  Rendered r = renderScene({.scene = scenePath("trees")}, 320, 240);
  ASSERT_TRUE(r.session);
  const LoadedCity& city = r.session->city;
  if (city.tree_models.indices[0].empty()) GTEST_SKIP() << "Kenney tree models not found";
  EXPECT_EQ(city.tree_stats.mapped, 5u);
  EXPECT_EQ(city.tree_stats.in_rows, 11u);  // 80 m every 8 m
  EXPECT_GT(city.tree_stats.in_forests, 10u);
  for (const TreeInstance& tree : city.trees) {
    // Nothing in the clearing (the multipolygon's inner ring).
    EXPECT_FALSE(tree.position.x > 28 && tree.position.x < 42 && tree.position.y > 26 &&
                 tree.position.y < 38);
  }
  EXPECT_EQ(r.session->diagnostics.count(), 0u);
  expectGolden("trees_birdseye", r);

  const PrepassComparison c =
      renderWithAndWithoutPrepass({.scene = scenePath("trees")}, 256, 192);
  ASSERT_TRUE(c.ok);
  const double factor_with = shadedPerCoveredPixel(c.with);
  std::printf("trees 256x192: colour-pass shading per covered pixel %.3f with prepass, %.3f "
              "without\n", factor_with, shadedPerCoveredPixel(c.without));
  EXPECT_LE(factor_with, 1.05);
  EXPECT_GE(factor_with, 0.99);
  EXPECT_EQ(c.validation_messages, 0u);
}

// Street furniture along an east-west street, at street level: lamps, a bench, a post box, a
// phone, bollards, a hydrant, signals and bus stops, one instanced draw per kind beside the
// trees' draws; the prepass still shades each covered pixel once.
TEST(ImageRender, FurnitureStreetLevel) {
  Rendered r = renderScene({.scene = scenePath("furniture")}, 320, 240);
  ASSERT_TRUE(r.session);
  const LoadedCity& city = r.session->city;
  ASSERT_EQ(city.furniture.size(), 14u);
  auto count = [&](FurnitureKind kind) {
    return city.furniture_stats.per_kind[static_cast<std::size_t>(kind)];
  };
  EXPECT_EQ(count(FurnitureKind::StreetLamp), 3u);
  EXPECT_EQ(count(FurnitureKind::TrafficSignals), 2u);
  EXPECT_EQ(count(FurnitureKind::Bollard), 2u);
  EXPECT_EQ(count(FurnitureKind::BusShelter), 1u);
  EXPECT_EQ(count(FurnitureKind::BusStop), 1u);
  EXPECT_EQ(city.furniture_stats.without_road, 0u);
  EXPECT_EQ(r.session->diagnostics.count(), 0u);
  expectGolden("furniture_street", r);

  const PrepassComparison c =
      renderWithAndWithoutPrepass({.scene = scenePath("furniture")}, 256, 192);
  ASSERT_TRUE(c.ok);
  const double factor_with = shadedPerCoveredPixel(c.with);
  std::printf("furniture 256x192: colour-pass shading per covered pixel %.3f with prepass, %.3f "
              "without\n", factor_with, shadedPerCoveredPixel(c.without));
  EXPECT_LE(factor_with, 1.05);
  EXPECT_GE(factor_with, 0.99);
  EXPECT_EQ(c.validation_messages, 0u);
}

class MonacoImage : public ::testing::Test {
 protected:
  void SetUp() override {
    const fs::path scenes = fs::path(POLIS_SOURCE_DIR) / "scenes";
    if (!findDataFile("monaco.osm.pbf", scenes).found || !findDataFile("dem/N43E007.hgt", scenes).found)
      GTEST_SKIP() << "monaco.osm.pbf or dem/N43E007.hgt not found (set POLIS_DATA)";
  }
};

// Terrain from SRTM: the harbour with the sea, the quays and the town climbing the slopes;
// buildings stand on the terrain and the layers lie on it.
TEST_F(MonacoImage, HarbourOnTerrain) {
  const std::string scene = (fs::path(POLIS_SOURCE_DIR) / "scenes" / "monaco.toml").string();
  Rendered r = renderScene({.scene = scene, .view = "harbour"}, 320, 240);
  ASSERT_TRUE(r.session);
  const LoadedCity& city = r.session->city;
  ASSERT_TRUE(city.terrain && !city.terrain->isFlat());
  EXPECT_FALSE(city.terrain_chunks.empty());
  EXPECT_EQ(r.session->diagnostics.count("terrain-flat"), 0u);
  EXPECT_EQ(r.session->diagnostics.count("dem-no-coverage"), 0u);
  // The slopes are real: buildings span tens of metres of base height.
  EXPECT_GT(city.mesh.bounds_max.z - city.mesh.bounds_min.z, 100.0f);
  expectGolden("monaco_harbour", r);
}

class AachenImage : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!findDataFile("aachen.osm.pbf", fs::path(POLIS_SOURCE_DIR) / "scenes").found)
      GTEST_SKIP() << "aachen.osm.pbf not found (set POLIS_DATA)";
  }
};

TEST_F(AachenImage, DomView) {
  Rendered r = renderScene({.view = "dom"}, 320, 240);
  ASSERT_TRUE(r.session);
  EXPECT_GT(r.session->city.mesh.buildings.size(), 30000u);
  // No DEM in the scene: flat ground by choice, without a notice.
  EXPECT_TRUE(r.session->city.terrain->isFlat());
  EXPECT_EQ(r.session->diagnostics.count("terrain-flat"), 0u);
  EXPECT_EQ(r.session->diagnostics.count("dem-no-coverage"), 0u);
  EXPECT_GT(r.session->city.ground.indices.size(), 300000u);
  expectGolden("aachen_dom", r);
}

// The Z-prepass promise: each visible pixel is shaded once. Without it the overdraw factor is
// measured and printed. Counted by the colour shaders themselves: lavapipe's pipeline
// statistic counts fragments before the depth test, so it cannot show what the prepass saves.
TEST_F(AachenImage, PrepassShadesEachCoveredPixelOnce) {
  const PrepassComparison c = renderWithAndWithoutPrepass({.view = "markt"}, 256, 256);
  ASSERT_TRUE(c.ok);
  ASSERT_GT(c.with.covered_pixels, 1000u);
  const double factor_with = shadedPerCoveredPixel(c.with);
  const double factor_without = shadedPerCoveredPixel(c.without);
  std::printf("markt 256x256: colour-pass shading per covered pixel %.3f with prepass, %.3f without\n",
              factor_with, factor_without);
  EXPECT_LE(factor_with, 1.05);
  EXPECT_GT(factor_without, factor_with);
  EXPECT_EQ(c.validation_messages, 0u);
}

}  // namespace
}  // namespace polis
