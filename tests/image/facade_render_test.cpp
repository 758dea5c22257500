// Grammar facades on the device (lavapipe in CI, validation on): the terminal each visible wall
// pixel shows equals the CPU reference evaluator's at that pixel's wall point, doors stand at
// the OSM entrances, and the library's look is pinned by goldens near and far.
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <gtest/gtest.h>

#include "engine/modules/facade_module.hpp"
#include "scene/facade_shader.hpp"
#include "apps/image_output.hpp"
#include "scene/session.hpp"
#include "city/window_lights.hpp"
#include "engine/camera.hpp"
#include "grammar/evaluator.hpp"
#include "grammar/library.hpp"
#include "importers/facade_assets.hpp"
#include "golden.hpp"

namespace polis {
namespace {

namespace fs = std::filesystem;

constexpr uint32_t kWidth = 384, kHeight = 288;

std::string facadeScene() {
  return (fs::path(POLIS_TEST_DATA_DIR) / "scenes" / "facades.toml").string();
}

grammar::Library loadShippedLibrary() {
  const auto result = grammar::loadLibrary({fs::path(POLIS_SOURCE_DIR) / "grammar" / "library"});
  EXPECT_TRUE(result.ok) << grammar::formatDiagnostics(result.diagnostics);
  return result.library;
}

struct FacadeRender {
  std::unique_ptr<Session> session;
  Camera camera;
  FrameResult frame;
  uint32_t validation_messages = 0;
};

struct Walls {
  bool grammars = true;    // false: flat walls, the baseline the grammar pass is measured against
  bool statistics = false;  // count shaded fragments and grammar evaluations
};

FacadeRender render(const std::string& view, bool terminal_ids, float night = 0,
                    float hour = 12, bool proxies = true, Walls walls = {}) {
  FacadeRender r;
  int exit_code = 0;
  const SourceArgs source{.scene = facadeScene(), .view = view};
  r.session = openSession(source, exit_code);
  EXPECT_TRUE(r.session) << "exit code " << exit_code;
  if (!r.session) return r;
  const auto camera = resolveCamera(source, *r.session);
  EXPECT_TRUE(camera);
  if (!camera) return r;
  r.camera = *camera;
  auto renderer = Renderer::create({.validate = true, .gpu_name = {}});
  uploadCity(*renderer, r.session->city);
  if (walls.grammars) {
    EXPECT_TRUE(useFacadeGrammars(*renderer, {fs::path(POLIS_SOURCE_DIR) / "grammar" / "library"},
                                  {}, r.session->diagnostics, true));
  }
  FrameOptions options;
  options.pipeline_statistics = walls.statistics;
  options.width = kWidth;
  options.height = kHeight;
  options.modules.set(FacadeFrameOptions{.terminal_ids = terminal_ids, .detail_proxies = proxies});
  options.night = night;
  options.local_hour = hour;
  r.frame = renderer->render(r.camera, options);
  r.validation_messages = renderer->validationMessageCount();
  return r;
}

struct WallHit {
  const FacadeFrame* frame = nullptr;
  float u = 0, v = 0;
};

// The wall the pixel centre's view ray meets first, and where on it (facade metres).
std::optional<WallHit> wallAtPixel(const CityMesh& mesh, const Camera& camera, uint32_t x,
                                   uint32_t y) {
  const glm::dmat4 inverse = glm::inverse(glm::dmat4(viewProjection(camera, double(kWidth) / kHeight)));
  const double nx = (x + 0.5) / kWidth * 2 - 1, ny = (y + 0.5) / kHeight * 2 - 1;
  glm::dvec4 far_point = inverse * glm::dvec4(nx, ny, 0.5, 1);
  const glm::dvec3 dir = glm::normalize(glm::dvec3(far_point) / far_point.w - camera.position);
  std::optional<WallHit> best;
  double best_t = std::numeric_limits<double>::max();
  for (const FacadeFrame& f : mesh.facades) {
    const glm::dvec3 n(f.normal);
    const double denom = glm::dot(dir, n);
    if (denom >= -1e-6) continue;  // back face or edge-on: the GPU culls those too
    const glm::dvec3 a(f.start_base);
    const double t = glm::dot(a - camera.position, n) / denom;
    if (t <= 0 || t >= best_t) continue;
    const glm::dvec3 p = camera.position + dir * t;
    const glm::dvec2 along(f.direction);
    const double u = glm::dot(glm::dvec2(p) - glm::dvec2(a), along);
    const double v = p.z - a.z;
    if (u < 0 || u > f.width_m || v < 0 || v > f.height_m) continue;
    best_t = t;
    best = WallHit{&f, float(u), float(v)};
  }
  return best;
}

grammar::EvalResult cpuAt(const grammar::Library& library, const WallHit& hit) {
  grammar::FacadeAttributes a = hit.frame->attributes;
  const uint32_t g = hit.frame->grammar ? hit.frame->grammar - 1
                                        : library.grammarForClass(a.building_class);
  return grammar::evaluate(library, g, a, hit.u, hit.v);
}

uint32_t terminalAt(const FrameResult& frame, uint32_t x, uint32_t y) {
  const uint8_t* p = &frame.rgba[(size_t(y) * frame.width + x) * 4];
  return uint32_t(p[0]) | (uint32_t(p[1]) << 8);
}

TEST(FacadeImage, TerminalIdsMatchCpuEvaluatorPerPixel) {
  const grammar::Library library = loadShippedLibrary();
  for (const std::string view : {"near", "shop", "church"}) {
    FacadeRender r = render(view, true);
    ASSERT_TRUE(r.session);
    ASSERT_EQ(r.validation_messages, 0u);
    const CityMesh& mesh = r.session->city.mesh;
    std::vector<int64_t> cpu(size_t(kWidth) * kHeight, -1);  // cell identity, -1: no wall
    std::vector<uint32_t> cpu_terminal(cpu.size(), 0);
    for (uint32_t y = 0; y < kHeight; ++y)
      for (uint32_t x = 0; x < kWidth; ++x) {
        const auto hit = wallAtPixel(mesh, r.camera, x, y);
        if (!hit) continue;
        const auto e = cpuAt(library, *hit);
        const auto wall = hit->frame - mesh.facades.data();
        cpu[size_t(y) * kWidth + x] = (int64_t(wall) << 32) | e.cell_key;
        cpu_terminal[size_t(y) * kWidth + x] = e.terminal;
      }
    std::size_t compared = 0, mismatched = 0;
    for (uint32_t y = 1; y + 1 < kHeight; ++y)
      for (uint32_t x = 1; x + 1 < kWidth; ++x) {
        const size_t i = size_t(y) * kWidth + x;
        if (cpu[i] < 0) continue;
        // Within one pixel of a cell edge the two may round to different sides.
        if (cpu[i - 1] != cpu[i] || cpu[i + 1] != cpu[i] || cpu[i - kWidth] != cpu[i] ||
            cpu[i + kWidth] != cpu[i])
          continue;
        ++compared;
        if (terminalAt(r.frame, x, y) != cpu_terminal[i]) ++mismatched;
      }
    std::printf("%s: %zu wall pixels compared, %zu differ\n", view.c_str(), compared, mismatched);
    EXPECT_GT(compared, 20000u) << view;
    EXPECT_EQ(mismatched, 0u) << view;
  }
}

// Recesses are shown by intersecting the view ray with the cell's box, not by evaluating the
// grammar again at the recess's back: one evaluation per visible wall pixel, the same count the
// flat walls' shader gives for the same pixels, and none for hidden ones (depth EQUAL).
TEST(FacadeImage, GrammarRunsOncePerVisibleWallPixel) {
  for (const char* view : {"near", "shop"}) {
    SCOPED_TRACE(view);
    const FacadeRender grammar = render(view, false, 0, 12, false, {.grammars = true, .statistics = true});
    const FacadeRender flat = render(view, false, 0, 12, false, {.grammars = false, .statistics = true});
    EXPECT_GT(flat.frame.statistic(kFacadeEvaluations), 10000u);
    EXPECT_EQ(grammar.frame.statistic(kFacadeEvaluations), flat.frame.statistic(kFacadeEvaluations));
    EXPECT_LT(grammar.frame.statistic(kFacadeEvaluations), grammar.frame.color_shaded_fragments);
    EXPECT_EQ(grammar.validation_messages, 0u);
  }
}

TEST(FacadeImage, DoorsStandAtTheOsmEntrances) {
  const grammar::Library library = loadShippedLibrary();
  FacadeRender r = render("near", true);
  ASSERT_TRUE(r.session);
  const CityMesh& mesh = r.session->city.mesh;
  // The apartments' front: entrance=main 4.5 m and entrance=service 13.5 m from its west end.
  const FacadeFrame* front = nullptr;
  for (const FacadeFrame& f : mesh.facades)
    if (f.attributes.entrance_count == 2) front = &f;
  ASSERT_NE(front, nullptr);
  EXPECT_NEAR(front->attributes.entrance_u[0], 4.5f, 0.05f);
  EXPECT_NEAR(front->attributes.entrance_u[1], 13.5f, 0.05f);
  EXPECT_EQ(front->attributes.entrance_main_mask, 1u);
  const glm::mat4 view_proj = viewProjection(r.camera, double(kWidth) / kHeight);
  for (uint32_t e = 0; e < 2; ++e) {
    for (const float side : {-0.3f, 0.0f, 0.3f}) {
      const float u = front->attributes.entrance_u[e] + side;
      const glm::vec3 along(float(front->direction.x), float(front->direction.y), 0.0f);
      const glm::vec3 world = front->start_base + along * u + glm::vec3(0, 0, 1.0f);
      const glm::vec4 clip = view_proj * glm::vec4(world, 1.0f);
      const auto x = uint32_t((clip.x / clip.w * 0.5f + 0.5f) * kWidth);
      const auto y = uint32_t((clip.y / clip.w * 0.5f + 0.5f) * kHeight);
      ASSERT_LT(x, kWidth);
      ASSERT_LT(y, kHeight);
      const uint32_t terminal = terminalAt(r.frame, x, y);
      ASSERT_LT(terminal, library.terminals.size());
      const grammar::Material m = library.terminals[terminal].material;
      EXPECT_TRUE(m == grammar::Material::Door || m == grammar::Material::Frame)
          << "entrance " << e << " at u " << u << ": " << library.terminals[terminal].name;
    }
  }
  // Between the doors, at the same height, the ground floor is no door.
  const grammar::EvalResult between =
      grammar::evaluate(library, library.grammarForClass(front->attributes.building_class),
                        front->attributes, 9.0f, 1.0f);
  EXPECT_NE(library.terminals[between.terminal].material, grammar::Material::Door);
}

// The colour pass asks for one detail mesh per visible cell with an asset, no more: the set of
// cells the CPU evaluator finds under the pixels (within each asset's LOD distance). Proxy
// volumes, which add protruding detail whose wall is off screen, are off here
// (facade_proxy_test.cpp covers them).
TEST(FacadeImage, DetailRequestsMatchTheVisibleAssetCells) {
  const grammar::Library library = loadShippedLibrary();
  Diagnostics diagnostics;
  const FacadeAssetLibrary assets = loadFacadeAssets(
      fs::path(POLIS_SOURCE_DIR) / "assets" / "facade" / "catalogue.toml", diagnostics);
  ASSERT_EQ(diagnostics.count(), 0u);
  for (const std::string view : {"near", "shop"}) {
    FacadeRender r = render(view, false, 0, 12, false);
    ASSERT_TRUE(r.session);
    ASSERT_EQ(r.validation_messages, 0u);
    const CityMesh& mesh = r.session->city.mesh;
    std::set<std::pair<std::ptrdiff_t, uint32_t>> cells;
    for (uint32_t y = 0; y < kHeight; ++y)
      for (uint32_t x = 0; x < kWidth; ++x) {
        const auto hit = wallAtPixel(mesh, r.camera, x, y);
        if (!hit) continue;
        const auto e = cpuAt(library, *hit);
        const uint32_t asset = library.terminals[e.terminal].asset;
        if (asset == 0) continue;
        const FacadeAsset* a = assets.find(library.assets[asset - 1]);
        if (!a) continue;
        const glm::vec3 along(float(hit->frame->direction.x), float(hit->frame->direction.y), 0);
        const glm::vec3 world =
            hit->frame->start_base + along * hit->u + glm::vec3(0, 0, hit->v);
        if (glm::distance(glm::dvec3(world), r.camera.position) > a->entry.lod_distance_m) continue;
        cells.insert({hit->frame - mesh.facades.data(), e.cell_key});
      }
    std::printf("%s: %llu detail instances drawn, %zu asset cells visible on the CPU\n",
                view.c_str(), (unsigned long long)r.frame.statistic(kFacadeDetailInstances),
                cells.size());
    ASSERT_GT(cells.size(), 20u) << view;
    // Cells seen only through a pixel at their very edge may round either way.
    EXPECT_NEAR(double(r.frame.statistic(kFacadeDetailInstances)), double(cells.size()),
                0.03 * double(cells.size()) + 2.0)
        << view;
  }
}

// Windows light up through the evening: more lit at 22:00 than at 17:00, none by day.
TEST(FacadeImage, WindowsLightUpThroughTheEvening) {
  auto lit_pixels = [](const FrameResult& f) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < f.rgba.size(); i += 4)
      if (f.rgba[i] > 170 && f.rgba[i + 1] > 120 && f.rgba[i] > f.rgba[i + 2] + 40) ++n;
    return n;
  };
  const FacadeRender day = render("far", false, 0.0f, 21.0f);
  const FacadeRender evening = render("far", false, 1.0f, 17.0f);
  const FacadeRender late = render("far", false, 1.0f, 22.0f);
  ASSERT_TRUE(day.session && evening.session && late.session);
  EXPECT_EQ(late.validation_messages, 0u);
  const std::size_t d = lit_pixels(day.frame), e = lit_pixels(evening.frame), l = lit_pixels(late.frame);
  std::printf("warm lit pixels: day %zu, 17:00 %zu, 22:00 %zu\n", d, e, l);
  EXPECT_EQ(d, 0u);
  EXPECT_GT(e, 50u);
  EXPECT_GT(l, e + e / 2);
}

// The lit windows the CPU lists as light candidates are ones the image shows lit: pixels inside
// each visible lit cell of the street at 21:30 (a CPU ray cast confirms the wall is in front).
TEST(FacadeImage, LitWindowCandidatesAreTheWindowsTheImageShowsLit) {
  const grammar::Library library = loadShippedLibrary();
  const FacadeRender r = render("near", false, 1.0f, 21.5f);
  ASSERT_TRUE(r.session);
  ASSERT_EQ(r.validation_messages, 0u);
  const CityMesh& mesh = r.session->city.mesh;
  const auto lit = litWindows(library, mesh.facades, 1.0f, 21.5f);
  ASSERT_FALSE(lit.empty());
  const glm::dmat4 vp = viewProjection(r.camera, double(kWidth) / kHeight);
  auto warm = [&](uint32_t x, uint32_t y) {
    const uint8_t* p = &r.frame.rgba[(size_t(y) * kWidth + x) * 4];
    return p[0] > 170 && p[1] > 120 && p[0] > p[2] + 40;
  };
  // Warm pixels in the middle of a cell's projection (frames and mullions cover its edges).
  auto warmPixelsIn = [&](const WindowLightCandidate& w, int& pixels_in_view) {
    const FacadeFrame& f = mesh.facades[w.facade];
    const glm::dvec3 along(f.direction, 0.0);
    int warm_count = 0;
    pixels_in_view = 0;
    for (int iy = -3; iy <= 3; ++iy)
      for (int ix = -3; ix <= 3; ++ix) {
        const double sx = ix * 0.1, sy = iy * 0.1;
        const glm::dvec3 p = glm::dvec3(w.position) + along * (sx * w.size_m.x) +
                             glm::dvec3(0, 0, sy * w.size_m.y);
        const glm::dvec4 clip = vp * glm::dvec4(p, 1.0);
        if (clip.w <= 0) continue;
        const double x = (clip.x / clip.w * 0.5 + 0.5) * kWidth, y = (clip.y / clip.w * 0.5 + 0.5) * kHeight;
        if (x < 0 || y < 0 || x >= kWidth || y >= kHeight) continue;
        const auto seen = wallAtPixel(mesh, r.camera, uint32_t(x), uint32_t(y));
        if (!seen || seen->frame != &f) continue;  // another wall is in front
        ++pixels_in_view;
        warm_count += warm(uint32_t(x), uint32_t(y));
      }
    return warm_count;
  };
  std::size_t lit_seen = 0, lit_shown = 0;
  for (const WindowLightCandidate& w : lit) {
    if (w.light == WindowLight::Office) continue;  // cool light: not "warm" by the test's rule
    const FacadeFrame& f = mesh.facades[w.facade];
    if (glm::dot(glm::dvec3(f.normal), r.camera.position - glm::dvec3(w.position)) <= 0) continue;
    int in_view = 0;
    const int warm_count = warmPixelsIn(w, in_view);
    if (in_view < 40) continue;  // mostly off screen
    ++lit_seen;
    lit_shown += warm_count * 2 > in_view;
  }
  std::printf("lit window candidates: %zu; %zu of %zu warm ones in view show lit\n", lit.size(),
              lit_shown, lit_seen);
  ASSERT_GT(lit_seen, 8u);
  EXPECT_GE(double(lit_shown), 0.9 * double(lit_seen));
  // By day there are none, and the late evening has more than the afternoon.
  EXPECT_TRUE(litWindows(library, mesh.facades, 0.0f, 21.5f).empty());
  EXPECT_LT(litWindows(library, mesh.facades, 1.0f, 17.0f).size(), lit.size());
}

void expectFacadeGolden(const std::string& name, const std::string& view, float night = 0,
                        float hour = 12) {
  FacadeRender r = render(view, false, night, hour);
  ASSERT_TRUE(r.session);
  ASSERT_EQ(r.validation_messages, 0u) << "Vulkan validation reported messages";
  stampAttribution(r.frame.rgba, r.frame.width, r.frame.height, kOsmAttribution);
  auto result = test::compareWithGolden(name, r.frame.rgba, r.frame.width, r.frame.height);
  EXPECT_TRUE(result.ok) << result.message;
  std::printf("%s\n", result.message.c_str());
}

TEST(FacadeImage, LibraryGrammarsFar) { expectFacadeGolden("facades_far", "far"); }
TEST(FacadeImage, ApartmentsNear) { expectFacadeGolden("facades_near", "near"); }
TEST(FacadeImage, ShopFrontNear) { expectFacadeGolden("facades_shop", "shop"); }
TEST(FacadeImage, ApartmentsAtNight) { expectFacadeGolden("facades_night", "near", 1.0f, 21.5f); }
// Every library grammar near, with its detail meshes: office, industrial, garage, plain brick,
// church (residential and commercial above).
TEST(FacadeImage, OfficeNear) { expectFacadeGolden("facades_office", "office"); }
TEST(FacadeImage, IndustrialNear) { expectFacadeGolden("facades_industrial", "industrial"); }
TEST(FacadeImage, GarageNear) { expectFacadeGolden("facades_garage", "garage"); }
TEST(FacadeImage, PlainBrickNear) { expectFacadeGolden("facades_plain", "plain"); }
TEST(FacadeImage, ChurchNear) { expectFacadeGolden("facades_church", "church"); }
// Beyond the assets' LOD distances: the baked far LOD on the flat pass, no meshes.
TEST(FacadeImage, LibraryGrammarsDistantBaked) {
  expectFacadeGolden("facades_distant", "distant");
  const FacadeRender r = render("distant", false);
  EXPECT_EQ(r.frame.statistic(kFacadeDetailInstances), 0u);
}

}  // namespace
}  // namespace polis
