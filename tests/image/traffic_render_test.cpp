// SUMO's traffic drawn on the streets scene: vehicles stand on the rendered roads (the
// vehicle module draws them, culled like the other instances), the image differs from the one
// without traffic only where vehicles are, and no validation message comes.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "scene/city_inputs.hpp"
#include "scene/session.hpp"
#include "scene/traffic_view.hpp"
#include "traffic/sumo_tools.hpp"

namespace polis {
namespace {

namespace fs = std::filesystem;

const CullCount* culled(const FrameResult& frame, const std::string& name) {
  auto it = std::find_if(frame.culling.begin(), frame.culling.end(),
                         [&](const CullCount& c) { return c.name == name; });
  return it == frame.culling.end() ? nullptr : &*it;
}

TEST(TrafficRender, VehiclesStandOnTheStreetsOfTheScene) {
  if (!sumoHome()) GTEST_SKIP() << "SUMO not installed";
  ::setenv("POLIS_CACHE_DIR", (fs::temp_directory_path() / ("polis-traffic-render-" + std::to_string(getpid()))).c_str(), 1);
  SourceArgs source{.scene = (fs::path(POLIS_TEST_DATA_DIR) / "scenes" / "streets.toml").string()};
  int exit_code = 0;
  auto session = openSession(source, exit_code);
  ASSERT_TRUE(session) << exit_code;
  auto renderer = Renderer::create({.validate = true, .gpu_name = {}});
  uploadCity(*renderer, session->city);
  uploadInstances(*renderer, session->city);
  const auto camera = resolveCamera(source, *session);
  ASSERT_TRUE(camera);
  FrameOptions options;
  options.width = 192;
  options.height = 128;
  const FrameResult without = renderer->render(*camera, options);

  Diagnostics diagnostics;
  const auto traffic = simulateTrafficAt(*session, 8 * 3600.0, {.seed = 3, .insertion_density = 600}, diagnostics);
  ASSERT_TRUE(traffic) << (diagnostics.count() ? diagnostics.all()[0].message : "");
  const std::vector<VehicleState>* vehicles = &traffic->vehicles;
  ASSERT_GT(vehicles->size(), 3u);
  showVehicles(*renderer, session->city, *vehicles);
  const FrameResult with = renderer->render(*camera, options);
  const CullCount* drawn = culled(with, "vehicles");
  ASSERT_NE(drawn, nullptr);
  EXPECT_EQ(drawn->total, vehicles->size());
  EXPECT_GT(drawn->drawn, 0u);
  // Vehicles cover some of the image, not all of it.
  std::size_t changed = 0;
  for (std::size_t p = 0; p < with.rgba.size(); p += 4)
    changed += !std::equal(&with.rgba[p], &with.rgba[p] + 3, &without.rgba[p]);
  EXPECT_GT(changed, 10u);
  EXPECT_LT(changed, with.rgba.size() / 4 / 4);
  EXPECT_EQ(renderer->validationMessageCount(), 0u);
  fs::remove_all(std::getenv("POLIS_CACHE_DIR"));
}

}  // namespace
}  // namespace polis
