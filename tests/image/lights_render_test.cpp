// Night lights on a hand-written scene (tests/data/scenes/lights.toml), validation on:
// clustered Forward+ and brute force give the same image, lights actually light it, and the
// scene's lights come from the expected sources.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "apps/city_lights.hpp"
#include "apps/image_output.hpp"
#include "apps/session.hpp"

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
  renderer_->setLights(session_->city.lights, extra);
  FrameOptions o = night();
  const FrameResult clustered = renderer_->render(*camera, o);
  o.lights = LightMode::Brute;
  const FrameResult brute = renderer_->render(*camera, o);
  o.lights = LightMode::Off;
  const FrameResult off = renderer_->render(*camera, o);
  renderer_->setLights(session_->city.lights);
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

}  // namespace
}  // namespace polis
