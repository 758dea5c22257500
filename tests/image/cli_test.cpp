// The polis command as a user runs it: exit codes, messages, output files, attribution.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "../support/shell_run.hpp"

namespace {

namespace fs = std::filesystem;

using PolisRun = polis::test::ShellRun;

PolisRun polis(const std::string& args, const fs::path& working_dir = {}) {
  const std::string cd = working_dir.empty() ? "" : "cd '" + working_dir.string() + "' && ";
  return polis::test::runShell(cd + "POLIS_VALIDATE=1 " + POLIS_BINARY + " " + args);
}

std::string scene(const std::string& name) {
  return (fs::path(POLIS_TEST_DATA_DIR) / "scenes" / (name + ".toml")).string();
}

std::string actual(const std::string& name) {
  fs::create_directories(POLIS_ACTUAL_DIR);
  return (fs::path(POLIS_ACTUAL_DIR) / name).string();
}

TEST(Cli, HelpListsCommands) {
  PolisRun r = polis("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("render"), std::string::npos);
  PolisRun rr = polis("render --help");
  EXPECT_EQ(rr.exit_code, 0);
  for (const char* opt : {"--scene", "--osm", "--view", "--camera", "--size", "--out", "--timings",
                          "--validate", "--gpu", "--no-prepass"})
    EXPECT_NE(rr.output.find(opt), std::string::npos) << opt;
}

TEST(Cli, CleanSceneRendersWithoutWarningsUnderStrict) {
  const std::string out = actual("cli_block.png");
  const std::string json = actual("cli_block.json");
  fs::remove(out);
  PolisRun r = polis("render --scene " + scene("block") + " --size 128x96 --validate --strict --timings --timings-json " +
                json + " --out " + out);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out));
  EXPECT_NE(r.output.find("OpenStreetMap contributors"), std::string::npos);
  EXPECT_NE(r.output.find("depth"), std::string::npos) << "--timings prints per-pass times";
  std::ifstream j(json);
  std::string text((std::istreambuf_iterator<char>(j)), {});
  EXPECT_NE(text.find("\"color\""), std::string::npos) << text;
}

// Culling is the default: --no-cull draws everything (its report says so), --cull is still
// accepted, and the two together are refused.
TEST(Cli, NoCullDrawsEverythingAndCullStaysAccepted) {
  const std::string out = actual("cli_cull.png");
  // The birdseye view turned to look away from most of the town.
  const std::string view = " --camera 49.998785,6.0,118,180,-45,55";
  PolisRun culled =
      polis("render --scene " + scene("streets") + view + " --size 96x64 --timings --out " + out);
  EXPECT_EQ(culled.exit_code, 0) << culled.output;
  PolisRun unculled = polis("render --scene " + scene("streets") + view +
                            " --size 96x64 --timings --no-cull --out " + out);
  EXPECT_EQ(unculled.exit_code, 0) << unculled.output;
  EXPECT_EQ(unculled.output.find("vulkan error"), std::string::npos) << unculled.output;
  // "culling: walls drawn D of T": culled frames draw fewer walls than --no-cull frames.
  const auto drawn = [](const std::string& output) {
    unsigned d = 0, t = 0;
    const std::size_t at = output.find("culling: walls drawn ");
    if (at != std::string::npos) std::sscanf(output.c_str() + at, "culling: walls drawn %u of %u", &d, &t);
    return std::make_pair(d, t);
  };
  const auto [culled_drawn, culled_total] = drawn(culled.output);
  const auto [all_drawn, all_total] = drawn(unculled.output);
  EXPECT_GT(all_total, 0u) << unculled.output;
  EXPECT_EQ(all_drawn, all_total);
  EXPECT_EQ(culled_total, all_total);
  EXPECT_LT(culled_drawn, culled_total) << culled.output;
  EXPECT_EQ(polis("render --scene " + scene("streets") + " --size 96x64 --cull --out " + out).exit_code, 0);
  EXPECT_EQ(polis("render --scene " + scene("streets") + " --cull --no-cull --out " + out).exit_code, 2);
}

TEST(Cli, MissingDataListsPathsTriedAndExits2) {
  PolisRun r = polis("render --osm no-such-city.osm.pbf --out " + actual("never.png"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("tried"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("POLIS_DATA"), std::string::npos) << r.output;
}

TEST(Cli, GarbageFileExits2) {
  const std::string bad = actual("garbage.osm");
  std::ofstream(bad) << "this is not OSM at all <<<";
  PolisRun r = polis("render --osm " + bad + " --out " + actual("garbage.png"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

TEST(Cli, BadInputRendersWithWarningsAndStrictExits1) {
  PolisRun lenient = polis("render --scene " + scene("bad_input") + " --size 96x64 --out " + actual("cli_bad.png"));
  EXPECT_EQ(lenient.exit_code, 0) << lenient.output;
  EXPECT_NE(lenient.output.find("warning"), std::string::npos) << lenient.output;
  PolisRun strict = polis("render --scene " + scene("bad_input") + " --size 96x64 --strict --out " +
                     actual("cli_bad_strict.png"));
  EXPECT_EQ(strict.exit_code, 1) << strict.output;
}

TEST(Cli, MalformedCameraAndSizeExit2) {
  EXPECT_EQ(polis("render --scene " + scene("block") + " --camera 1,2,3 --out " + actual("x.png")).exit_code, 2);
  EXPECT_EQ(polis("render --scene " + scene("block") + " --size 12xfoo --out " + actual("x.png")).exit_code, 2);
  EXPECT_EQ(polis("render --scene " + scene("block") + " --view nowhere --out " + actual("x.png")).exit_code, 2);
  // Ranges alone let NaN through: floating options are checked for a finite value first.
  PolisRun hour = polis("render --scene " + scene("block") + " --hour nan --out " + actual("x.png"));
  EXPECT_EQ(hour.exit_code, 2) << hour.output;
  EXPECT_NE(hour.output.find("--hour: is not a finite number: nan"), std::string::npos) << hour.output;
  EXPECT_EQ(polis("render --scene " + scene("block") + " --tile-size inf --out " + actual("x.png")).exit_code, 2);
}

TEST(Cli, BadCameraAndViewStopBeforeTheImport) {
  // Checked before the city is read: no import summary ("buildings: N ...") is printed.
  PolisRun lat = polis("render --scene " + scene("block") + " --camera 95,6,100,0,-30,60 --out " + actual("x.png"));
  EXPECT_EQ(lat.exit_code, 2) << lat.output;
  EXPECT_NE(lat.output.find("--camera: latitude = 95 is outside [-90, 90]"), std::string::npos) << lat.output;
  EXPECT_EQ(lat.output.find("buildings:"), std::string::npos) << lat.output;
  PolisRun nan = polis("render --scene " + scene("block") + " --camera 50,6,nan,0,-30,60 --out " + actual("x.png"));
  EXPECT_EQ(nan.exit_code, 2) << nan.output;
  EXPECT_NE(nan.output.find("altitude"), std::string::npos) << nan.output;
  PolisRun view = polis("render --scene " + scene("block") + " --view nowhere --out " + actual("x.png"));
  EXPECT_EQ(view.exit_code, 2) << view.output;
  EXPECT_NE(view.output.find("has no view 'nowhere'; views: birdseye"), std::string::npos) << view.output;
  EXPECT_EQ(view.output.find("buildings:"), std::string::npos) << view.output;
  PolisRun dir = polis("render --scene " + fs::path(POLIS_TEST_DATA_DIR).string() + " --out " + actual("x.png"));
  EXPECT_EQ(dir.exit_code, 2) << dir.output;
  EXPECT_NE(dir.output.find("is a directory"), std::string::npos) << dir.output;
}

TEST(Cli, OsmFileBesideTheUserIsFoundFirst) {
  // A relative --osm path names the file in the working directory before the data folders.
  const fs::path dir = fs::path(POLIS_ACTUAL_DIR) / "cwd_osm";
  fs::create_directories(dir);
  fs::copy_file(fs::path(POLIS_TEST_DATA_DIR) / "osm" / "scene_block.osm", dir / "my-block.osm",
                fs::copy_options::overwrite_existing);
  const std::string out = (dir / "my-block.png").string();
  fs::remove(out);
  PolisRun r = polis("render --osm my-block.osm --size 64x48 --out " + out, dir);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out));
}

TEST(Cli, TruncatedPbfStillRenders) {
  const fs::path source = fs::path(POLIS_SOURCE_DIR) / ".." / "shared" / "data" / "monaco.osm.pbf";
  if (!fs::exists(source)) GTEST_SKIP() << "monaco.osm.pbf not available";
  const std::string cut = actual("monaco-truncated.osm.pbf");
  {
    std::ifstream in(source, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(cut, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() * 9 / 10));
  }
  PolisRun r = polis("render --osm " + cut + " --size 96x64 --out " + actual("monaco-truncated.png"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("truncated"), std::string::npos) << r.output;
}

}  // namespace

namespace {

TEST(Cli, EvalHeightsBeatsTheTypeDefaultOnAachen) {
  const fs::path source = fs::path(POLIS_SOURCE_DIR) / ".." / "shared" / "data" / "aachen.osm.pbf";
  if (!fs::exists(source)) GTEST_SKIP() << "aachen.osm.pbf not available";
  PolisRun r = polis("eval heights --osm " + source.string() + " --holdout 0.2 --seed 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto at = r.output.find("MAE estimator/baseline ");
  ASSERT_NE(at, std::string::npos) << r.output;
  const double ratio = std::stod(r.output.substr(at + 23));
  EXPECT_LT(ratio, 0.7) << "the neighbourhood estimate must be at least 30% better:\n" << r.output;
  EXPECT_EQ(polis("eval heights --osm " + source.string() + " --holdout 1.5").exit_code, 2);
}

}  // namespace
