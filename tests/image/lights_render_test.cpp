// Night lights on a hand-written scene (tests/data/scenes/lights.toml), validation on:
// clustered Forward+ and brute force give the same image, lights actually light it, and the
// scene's lights come from the expected sources.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "scene/city_inputs.hpp"
#include "scene/city_lights.hpp"
#include "apps/image_output.hpp"
#include "scene/session.hpp"
#include "engine/camera.hpp"

#include <glm/mat4x4.hpp>

namespace polis {
namespace {

namespace fs = std::filesystem;

struct Diff {
  double mean = 0;  // mean absolute difference per channel, 0..255
  int max = 0;
  double over_4 = 0;  // share of pixels with a channel more than 4 levels apart
};

Diff compare(const FrameResult& a, const FrameResult& b) {
  Diff d;
  const std::size_t pixels = std::size_t(a.width) * a.height;
  std::size_t over = 0;
  double sum = 0;
  for (std::size_t p = 0; p < pixels; ++p) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int e = std::abs(int(a.rgba[p * 4 + c]) - int(b.rgba[p * 4 + c]));
      sum += e;
      worst = std::max(worst, e);
    }
    d.max = std::max(d.max, worst);
    over += worst > 4;
  }
  d.mean = sum / (pixels * 3.0);
  d.over_4 = double(over) / pixels;
  return d;
}

void save(const FrameResult& f, const std::string& name) {
  const fs::path dir = fs::path(POLIS_ACTUAL_DIR);
  fs::create_directories(dir);
  std::string error;
  writePng((dir / (name + ".png")).string(), f.rgba, f.width, f.height, kOsmAttribution, error);
}

class LightsImage : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    source_.scene = (fs::path(POLIS_TEST_DATA_DIR) / "scenes" / "lights.toml").string();
    int exit_code = 0;
    session_ = openSession(source_, exit_code).release();
    ASSERT_TRUE(session_) << exit_code;
    renderer_ = Renderer::create({.validate = true, .gpu_name = {}}).release();
    uploadCity(*renderer_, session_->city);
  }
  static void TearDownTestSuite() {
    EXPECT_EQ(renderer_->validationMessageCount(), 0u);
    delete renderer_;
    delete session_;
  }
  FrameOptions night() const {
    FrameOptions o;
    o.width = 256;
    o.height = 192;
    o.night = 1;
    o.local_hour = 21.5f;
    o.weekday = 0;
    return o;
  }
  static inline SourceArgs source_;
  static inline Session* session_ = nullptr;
  static inline Renderer* renderer_ = nullptr;
};

TEST_F(LightsImage, SourcesFromTheScene) {
  const CityLightStats& s = session_->city.light_stats;
  const auto kind = [&](LightKind k) { return s.counts.per_kind[std::size_t(k)]; };
  EXPECT_EQ(kind(LightKind::MappedLamp), 5u);  // four lamps, one with two heads
  EXPECT_GT(kind(LightKind::GeneratedLamp), 10u);
  EXPECT_GT(s.lamps.suppressed, 0u) << "the mapped lamps cover the western street";
  EXPECT_GE(kind(LightKind::ShopFront), 3u);
  EXPECT_GE(kind(LightKind::Sign), 3u);
  EXPECT_EQ(s.shops.bad_hours, 1u);
  EXPECT_EQ(session_->diagnostics.count("bad-opening-hours"), 1u);
  for (const LightSource& l : session_->city.lights.lights)
    EXPECT_GT(std::abs(l.position.y - 45.0f), 2.0f) << "a lamp on the lit=no footway";
}

TEST_F(LightsImage, ClusteredEqualsBruteForce) {
  const auto camera = resolveCamera(source_, *session_);
  ASSERT_TRUE(camera);
  // Many lights: the scene's plus synthetic ones over the whole view.
  const std::vector<LightSource> extra = syntheticLights(600, 20, 20, 0, 140, 3);
  setCityLights(*renderer_, session_->city.lights, extra);
  FrameOptions o = night();
  const FrameResult clustered = renderer_->render(*camera, o);
  o.lights = LightMode::Brute;
  const FrameResult brute = renderer_->render(*camera, o);
  o.lights = LightMode::Off;
  const FrameResult off = renderer_->render(*camera, o);
  setCityLights(*renderer_, session_->city.lights);
  save(clustered, "lights_clustered");
  save(brute, "lights_brute");
  save(off, "lights_off");
  EXPECT_GT(clustered.lights_on, 600u);
  EXPECT_EQ(brute.lights_on, clustered.lights_on);
  const Diff same = compare(clustered, brute);
  EXPECT_LT(same.mean, 0.05) << "max " << same.max;
  EXPECT_LE(same.max, 3);
  const Diff lit = compare(clustered, off);
  EXPECT_GT(lit.mean, 5.0) << "the lights should light the scene";
  EXPECT_GT(lit.over_4, 0.3);
}

TEST_F(LightsImage, DaylightUnchangedByLights) {
  const auto camera = resolveCamera(source_, *session_);
  ASSERT_TRUE(camera);
  FrameOptions o = night();
  o.night = 0;
  o.local_hour = 12;
  const FrameResult day = renderer_->render(*camera, o);
  EXPECT_EQ(day.lights_on, 0u);
  o.lights = LightMode::Off;
  const FrameResult off = renderer_->render(*camera, o);
  EXPECT_EQ(day.rgba, off.rgba);
}

TEST_F(LightsImage, ShopsCloseAndLampsStayOn) {
  const auto camera = resolveCamera(source_, *session_);
  ASSERT_TRUE(camera);
  FrameOptions o = night();
  o.local_hour = 21.5f;
  const uint32_t evening = renderer_->render(*camera, o).lights_on;
  o.local_hour = 23.5f;  // clothes shop closed (22:00); signs still on until midnight
  const uint32_t late = renderer_->render(*camera, o).lights_on;
  o.local_hour = 2.0f;   // signs off as well
  const uint32_t night_hours = renderer_->render(*camera, o).lights_on;
  EXPECT_LT(late, evening);
  EXPECT_LT(night_hours, late);
  const CityLightStats& s = session_->city.light_stats;
  EXPECT_EQ(night_hours, s.counts.per_kind[std::size_t(LightKind::MappedLamp)] +
                             s.counts.per_kind[std::size_t(LightKind::GeneratedLamp)]);
}

// Lit lamp heads are seen glowing where they stand (lamp_glow sprites), shop lights are not
// (their light comes out of the shop window the facade draws), and nothing glows with the
// lights off.
TEST_F(LightsImage, LampHeadsGlowWhereTheyStand) {
  const auto camera = resolveCamera(source_, *session_);
  ASSERT_TRUE(camera);
  FrameOptions o = night();
  const FrameResult lit = renderer_->render(*camera, o);
  o.lights = LightMode::Off;
  const FrameResult off = renderer_->render(*camera, o);
  save(lit, "lights_glow");
  const glm::dmat4 vp(viewProjection(*camera, double(o.width) / o.height));
  auto luminance = [&](const FrameResult& f, int x, int y) {
    const uint8_t* p = &f.rgba[(std::size_t(y) * f.width + std::size_t(x)) * 4];
    return (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
  };
  int lamps = 0, glowing = 0;
  for (const LightSource& l : session_->city.lights.lights) {
    if (l.kind != LightKind::MappedLamp && l.kind != LightKind::GeneratedLamp) continue;
    const glm::dvec4 clip = vp * glm::dvec4(glm::dvec3(l.position), 1.0);
    if (clip.w <= 0) continue;
    const int x = int((clip.x / clip.w + 1) / 2 * o.width), y = int((clip.y / clip.w + 1) / 2 * o.height);
    if (x < 2 || y < 2 || x >= int(o.width) - 2 || y >= int(o.height) - 2) continue;
    ++lamps;
    double brightest = 0, unlit = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        brightest = std::max(brightest, luminance(lit, x + dx, y + dy));
        unlit = std::max(unlit, luminance(off, x + dx, y + dy));
      }
    glowing += brightest > 0.6 && brightest > unlit + 0.3;
  }
  EXPECT_GE(lamps, 8);
  // From this corner 6 of the 19 stand behind the two buildings' roofs.
  EXPECT_GE(glowing, 12) << glowing << " of " << lamps << " lamps in view glow";
}

}  // namespace
}  // namespace polis
