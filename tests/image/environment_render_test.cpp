// Sun, sky and weather on the facade test scene (tests/data/scenes/facades.toml), validation on:
// day, dusk and night ordered by sky brightness, the sun's disc where the sun is by day and
// nowhere at night, and every weather state visibly its own (overcast without a disc and with
// less contrast, rain streaks only while it rains, wet ground darker, fog greying the far walls).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include <gtest/gtest.h>

#include "apps/environment_args.hpp"
#include "apps/image_output.hpp"
#include "scene/session.hpp"
#include "engine/atmosphere_uniforms.hpp"
#include "engine/camera.hpp"

namespace polis {
namespace {

namespace fs = std::filesystem;

constexpr uint32_t kWidth = 192, kHeight = 144;

double srgbToLinear(uint8_t v) {
  const double c = v / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
uint8_t linearToSrgb(double c) {
  c = std::clamp(c, 0.0, 1.0);
  const double s = c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  return uint8_t(std::lround(s * 255.0));
}

// Linear luminance of pixel (x, y).
double luminanceAt(const FrameResult& f, uint32_t x, uint32_t y) {
  const uint8_t* p = &f.rgba[(std::size_t(y) * f.width + x) * 4];
  return 0.2126 * srgbToLinear(p[0]) + 0.7152 * srgbToLinear(p[1]) + 0.0722 * srgbToLinear(p[2]);
}

struct Stats {
  double mean = 0, stddev = 0, max = 0;
  uint32_t max_x = 0, max_y = 0;
};

// Over rows [y0, y1) of the image, the attribution corner excluded.
Stats luminanceStats(const FrameResult& f, uint32_t y0, uint32_t y1) {
  Stats s;
  double sum = 0, sum2 = 0;
  std::size_t n = 0;
  for (uint32_t y = y0; y < y1; ++y)
    for (uint32_t x = 0; x < f.width; ++x) {
      if (y > f.height - 16 && x > f.width / 2) continue;
      const double l = luminanceAt(f, x, y);
      sum += l;
      sum2 += l * l;
      ++n;
      if (l > s.max) s = {s.mean, s.stddev, l, x, y};
    }
  s.mean = sum / double(n);
  s.stddev = std::sqrt(std::max(sum2 / double(n) - s.mean * s.mean, 0.0));
  return s;
}

// Mean absolute difference per channel, 0..255.
double meanDifference(const FrameResult& a, const FrameResult& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i)
    if (i % 4 != 3) sum += std::abs(int(a.rgba[i]) - int(b.rgba[i]));
  return sum / (double(a.rgba.size()) * 0.75);
}

void save(const FrameResult& f, const std::string& name) {
  fs::create_directories(POLIS_ACTUAL_DIR);
  std::string error;
  writePng((fs::path(POLIS_ACTUAL_DIR) / (name + ".png")).string(), f.rgba, f.width, f.height,
           kOsmAttribution, error);
}

class EnvironmentImage : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    source_.scene = (fs::path(POLIS_TEST_DATA_DIR) / "scenes" / "facades.toml").string();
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

  // Frame options as `polis render --time T --tz Europe/Berlin --weather W` sets them.
  static FrameOptions at(const std::string& time, const std::string& weather) {
    EnvironmentArgs args;
    args.time = "2024-06-21T" + time;
    args.tz = "Europe/Berlin";
    args.weather = weather;
    std::string error;
    const auto choice = parseEnvironmentArgs(args, error);
    EXPECT_TRUE(choice) << error;
    FrameOptions o;
    o.width = kWidth;
    o.height = kHeight;
    Diagnostics diagnostics;
    int weekday = 0;
    applyEnvironment(*choice, session_->frame->origin(), o, diagnostics, &weekday);
    o.weekday = weekday;
    return o;
  }
  static Camera farView() { return *resolveCamera(source_, *session_); }
  // From the far view's place, looking at `direction`'s azimuth and `pitch_deg` up: high
  // enough that only sky is in view.
  static Camera skyView(const glm::vec3& direction, double pitch_deg) {
    Camera c = farView();
    c.heading_deg = std::atan2(direction.x, direction.y) * 180.0 / M_PI;
    c.pitch_deg = pitch_deg;
    return c;
  }
  static FrameResult render(const Camera& camera, const FrameOptions& o, const std::string& name) {
    FrameResult f = renderer_->render(camera, o);
    save(f, name);
    return f;
  }

  static inline SourceArgs source_;
  static inline Session* session_ = nullptr;
  static inline Renderer* renderer_ = nullptr;
};

TEST_F(EnvironmentImage, DayDuskNightSkyDarkens) {
  // The mean over the four quarters of the sky, 20 to 60 deg up.
  auto skyMean = [&](const std::string& time) {
    double sum = 0;
    for (int quarter = 0; quarter < 4; ++quarter) {
      const double a = quarter * M_PI / 2;
      const FrameResult f = render(skyView(glm::vec3(std::sin(a), std::cos(a), 0), 40), at(time, "sunny"),
                                   "env_sky_" + time.substr(0, 2) + "_" + std::to_string(quarter));
      sum += luminanceStats(f, 0, kHeight).mean / 4;
    }
    return sum;
  };
  const double l_day = skyMean("13:00"), l_dusk = skyMean("21:45"), l_night = skyMean("23:30");
  EXPECT_GT(l_day, l_dusk) << "dusk " << l_dusk << ", night " << l_night;
  EXPECT_GT(l_dusk, l_night);
  EXPECT_GT(l_night, 0.0) << "the night sky still has moon and city glow";
}

TEST_F(EnvironmentImage, SunDiscWhereTheSunIsByDayAndNoneAtNight) {
  const FrameOptions day = at("13:00", "sunny");
  const glm::vec3 sun = glm::normalize(day.sun_direction);
  const double elevation_deg = std::asin(sun.z) * 180.0 / M_PI;
  ASSERT_GT(elevation_deg, 55.0);
  const Camera camera = skyView(sun, elevation_deg - 8.0);
  const FrameResult f = render(camera, day, "env_sun_day");
  // The sun projected into the image.
  const glm::vec4 clip = viewProjection(camera, double(kWidth) / kHeight) *
                         glm::vec4(glm::vec3(camera.position) + sun * 1000.0f, 1.0f);
  const double px = (clip.x / clip.w * 0.5 + 0.5) * kWidth, py = (clip.y / clip.w * 0.5 + 0.5) * kHeight;
  const Stats s = luminanceStats(f, 0, kHeight);
  EXPECT_LT(std::hypot(s.max_x + 0.5 - px, s.max_y + 0.5 - py), 4.0)
      << "brightest at " << s.max_x << "," << s.max_y << ", sun at " << px << "," << py;
  EXPECT_GT(s.max, 0.95) << "the disc is white-hot";
  EXPECT_GT(s.max, 2.0 * s.mean);

  // At night, the same camera sees a sky without any disc-like highlight.
  const FrameResult n = render(camera, at("23:30", "sunny"), "env_sun_night");
  const Stats sn = luminanceStats(n, 0, kHeight);
  EXPECT_LT(sn.max, 0.2);
  EXPECT_LT(sn.max, 3.0 * sn.mean + 0.01);
}

TEST_F(EnvironmentImage, EveryWeatherStateLooksItsOwn) {
  const Camera camera = farView();
  const char* states[] = {"sunny", "cloudy", "overcast", "rain", "fog", "snow"};
  std::vector<FrameResult> frames;
  for (const char* w : states) frames.push_back(render(camera, at("13:00", w), std::string("env_weather_") + w));
  for (std::size_t i = 0; i < frames.size(); ++i)
    for (std::size_t j = i + 1; j < frames.size(); ++j)
      EXPECT_GT(meanDifference(frames[i], frames[j]), 2.0) << states[i] << " vs " << states[j];

  // Overcast: no sun disc towards the sun, and flatter light on the city.
  const FrameOptions sunny = at("13:00", "sunny"), overcast = at("13:00", "overcast");
  const glm::vec3 sun = glm::normalize(sunny.sun_direction);
  const Camera towards_sun = skyView(sun, std::asin(sun.z) * 180.0 / M_PI - 8.0);
  const Stats sky_overcast = luminanceStats(render(towards_sun, overcast, "env_sun_overcast"), 0, kHeight);
  EXPECT_LT(sky_overcast.max, 1.5 * sky_overcast.mean) << "no disc through the overcast";
  // The city below the horizon: without direct sun its faces differ less.
  const Stats city_sunny = luminanceStats(frames[0], kHeight / 2, kHeight);
  const Stats city_overcast = luminanceStats(frames[2], kHeight / 2, kHeight);
  EXPECT_LT(city_overcast.stddev / city_overcast.mean, city_sunny.stddev / city_sunny.mean);
}

TEST_F(EnvironmentImage, RainStreaksOnlyWhileRainingAndWetGroundDarker) {
  const Camera camera = farView();
  FrameOptions rain = at("13:00", "rain");
  const FrameResult raining = render(camera, rain, "env_rain");
  FrameOptions dry = rain;  // the same sky, no rain falling, the ground dry
  dry.atmosphere->weather.rain_intensity = 0;
  dry.atmosphere->weather.wetness = 0;
  const FrameResult after = render(camera, dry, "env_rain_dry");
  FrameOptions wet = dry;  // no rain falling, the ground still wet
  wet.atmosphere->weather.wetness = 1;
  const FrameResult wet_ground = render(camera, wet, "env_rain_wet");

  // Streaks: pixels the falling rain makes brighter than the same wet scene without it; the
  // same scene half a second later (clouds drifted, nothing falling) has none.
  auto brighter = [](const FrameResult& a, const FrameResult& b) {
    std::size_t n = 0;
    for (uint32_t y = 0; y < kHeight; ++y)
      for (uint32_t x = 0; x < kWidth; ++x) n += luminanceAt(a, x, y) > luminanceAt(b, x, y) + 0.01;
    return n;
  };
  EXPECT_GT(brighter(raining, wet_ground), std::size_t(kWidth * kHeight / 400)) << "rain streaks drawn";
  FrameOptions later = wet;
  later.atmosphere->time_s += 0.5f;
  const FrameResult wet_later = renderer_->render(camera, later);
  EXPECT_LT(brighter(wet_later, wet_ground), std::size_t(kWidth * kHeight / 4000));

  // The ground in the lower third: darker when wet.
  const double l_dry = luminanceStats(after, kHeight * 2 / 3, kHeight - 16).mean;
  const double l_wet = luminanceStats(wet_ground, kHeight * 2 / 3, kHeight - 16).mean;
  EXPECT_LT(l_wet, 0.9 * l_dry);
}

// Snow lies white on the ground (and roofs), not wet and dark: the ground in the lower third is
// much brighter than under the same overcast sky without it, while the walls keep their colour.
TEST_F(EnvironmentImage, LyingSnowWhitensTheGround) {
  const Camera camera = farView();
  FrameOptions bare = at("13:00", "overcast");
  FrameOptions snow = bare;
  snow.atmosphere->weather.snow_cover = 1;
  const FrameResult without = render(camera, bare, "env_snow_bare");
  const FrameResult with = render(camera, snow, "env_snow_lying");
  const double ground_bare = luminanceStats(without, kHeight * 2 / 3, kHeight - 16).mean;
  const double ground_snow = luminanceStats(with, kHeight * 2 / 3, kHeight - 16).mean;
  EXPECT_GT(ground_snow, 1.4 * ground_bare);
}

TEST_F(EnvironmentImage, FogGreysTheFarBuildings) {
  // 250 m further south, a narrow view over the buildings and the ground before them.
  Camera camera = farView();
  camera.position.y -= 250;
  camera.pitch_deg = -3;
  camera.fov_deg = 25;
  auto distanceToHaze = [&](const std::string& weather) {
    const FrameOptions o = at("13:00", weather);
    const glm::vec3 haze = frameAtmosphere(camera, *o.atmosphere).haze_colour;
    const FrameResult f = render(camera, o, "env_fog_" + weather);
    double sum = 0;
    std::size_t n = 0;
    for (uint32_t y = kHeight * 40 / 100; y < kHeight * 70 / 100; ++y)
      for (uint32_t x = 0; x < kWidth; ++x, ++n)
        for (int c = 0; c < 3; ++c)
          sum += std::abs(int(f.rgba[(std::size_t(y) * kWidth + x) * 4 + c]) - int(linearToSrgb(haze[c])));
    return sum / double(n * 3);
  };
  const double sunny = distanceToHaze("sunny");
  const double fog = distanceToHaze("fog");
  EXPECT_LT(fog, 0.5 * sunny) << "sunny " << sunny << ", fog " << fog;
}

}  // namespace
}  // namespace polis
