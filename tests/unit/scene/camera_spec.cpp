// Camera values from --camera and scene views: each must be finite and in its range, or the
// command stops before the import with a message naming the value and the range.
#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>

#include "scene/scene_file.hpp"

namespace polis {
namespace {

std::string errorOf(const std::string& spec) {
  try {
    parseCameraSpec(spec);
  } catch (const SceneError& e) {
    return e.what();
  }
  return {};
}

TEST(CameraSpec, ValidValuesPass) {
  const GeoCamera c = parseCameraSpec("50.7745,6.0878,2,80,2,70");
  EXPECT_DOUBLE_EQ(c.lat_deg, 50.7745);
  EXPECT_DOUBLE_EQ(c.fov_deg, 70);
  EXPECT_NO_THROW(parseCameraSpec("-90,180,-100,-720,-90,1.5"));
}

TEST(CameraSpec, OutOfRangeAndNonFiniteValuesAreNamed) {
  EXPECT_NE(errorOf("95,6,100,0,-30,60").find("latitude = 95 is outside [-90, 90]"), std::string::npos)
      << errorOf("95,6,100,0,-30,60");
  EXPECT_NE(errorOf("50,200,100,0,-30,60").find("longitude"), std::string::npos);
  EXPECT_NE(errorOf("nan,6,100,0,-30,60").find("latitude"), std::string::npos);
  EXPECT_NE(errorOf("50,6,inf,0,-30,60").find("altitude"), std::string::npos);
  EXPECT_NE(errorOf("50,6,100,nan,-30,60").find("heading"), std::string::npos);
  EXPECT_NE(errorOf("50,6,100,0,-95,60").find("pitch"), std::string::npos);
  EXPECT_NE(errorOf("50,6,100,0,-30,nan").find("field of view"), std::string::npos);
  EXPECT_NE(errorOf("50,6,100,0,-30,170").find("field of view"), std::string::npos);
  EXPECT_NE(errorOf("50,6,100,0,-30").find("6 numbers"), std::string::npos);
}

TEST(SceneFile, ViewsAndPathsAreChecked) {
  const auto dir = std::filesystem::temp_directory_path() / ("polis_scene_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  try {
    loadScene(dir);
    ADD_FAILURE() << "a directory loaded as a scene";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadScene(dir / "missing.toml"), SceneError);
  const auto file = dir / "bad_view.toml";
  std::ofstream(file) << "[data]\nosm = \"x.osm\"\n[views.up]\nlat = 50\nlon = 6\nalt_m = 10\npitch_deg = 120\n";
  try {
    loadScene(file);
    ADD_FAILURE() << "pitch 120 accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("[views.up]: pitch = 120"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(SceneFile, TrafficSectionIsReadAndChecked) {
  const auto dir = std::filesystem::temp_directory_path() / ("polis_traffic_scene_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "traffic.toml";
  std::ofstream(file) << "[data]\nosm = \"x.osm\"\n[traffic]\nenabled = true\nseed = 7\ndensity = 12.5\n"
                         "bicycles = 0.2\ncounts = \"counts.csv\"\nlive = \"https://example.org/counts\"\n";
  const Scene scene = loadScene(file);
  ASSERT_TRUE(scene.traffic);
  EXPECT_TRUE(scene.traffic->enabled);
  EXPECT_EQ(scene.traffic->seed, 7u);
  EXPECT_EQ(scene.traffic->density, 12.5);
  EXPECT_EQ(scene.traffic->bicycles, 0.2);
  EXPECT_EQ(scene.traffic->counts, "counts.csv");
  EXPECT_EQ(scene.traffic->live, "https://example.org/counts");
  std::ofstream(file) << "[data]\nosm = \"x.osm\"\n";
  EXPECT_FALSE(loadScene(file).traffic);
  for (const char* bad : {"enabled = 1", "seed = -1", "seed = 1.5", "density = 0", "density = \"lots\"",
                          "bicycles = 9", "counts = \"\"", "live = \"file:///etc/passwd\"", "speed = 3"}) {
    std::ofstream(file) << "[data]\nosm = \"x.osm\"\n[traffic]\n" << bad << "\n";
    try {
      loadScene(file);
      ADD_FAILURE() << bad << " accepted";
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("[traffic]"), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace polis
