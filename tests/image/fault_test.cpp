// Faults as a user meets them: the disk fills up (a file size limit, `ulimit -f`, stands in)
// while an image or baked tiles are written, and a bake is killed half-way. Each gives a
// message naming the file and the reason, leaves no half-written file a later run would take
// as valid, and a rerun gives what an undisturbed run gives.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "../support/shell_run.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;

using PolisRun = polis::test::ShellRun;

// `prefix` runs in the same shell first (a ulimit).
PolisRun polis(const std::string& args, const std::string& prefix = {}) {
  return polis::test::runShell("sh -c '" + prefix + "POLIS_VALIDATE=1 " + POLIS_BINARY + " " + args + " 2>&1'");
}

std::string scene(const std::string& name) {
  return (fs::path(POLIS_TEST_DATA_DIR) / "scenes" / (name + ".toml")).string();
}

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("polis_fault_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string readAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every file under `dir` by relative path, with its bytes.
std::map<std::string, std::string> filesUnder(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file()) files[fs::relative(entry.path(), dir).string()] = readAll(entry.path());
  return files;
}

bool anyPartialFile(const fs::path& dir) {
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.path().filename().string().find(".partial-") != std::string::npos) return true;
  return false;
}

TEST(Faults, FullDiskWhileWritingTheImageKeepsTheOldImage) {
  const fs::path dir = freshDir("render");
  const fs::path out = dir / "block.png";
  const std::string args = "render --scene " + scene("block") + " --size 128x96 --quiet --out " + out.string();
  ASSERT_EQ(polis(args).exit_code, 0);
  const std::string old_image = readAll(out);
  ASSERT_GT(old_image.size(), 2u * 1024u);
  // 2 KiB per file: less than the image.
  const PolisRun r = polis(args, "ulimit -f 4; ");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(out.string()), std::string::npos) << r.output;
  EXPECT_EQ(readAll(out), old_image);
  EXPECT_FALSE(anyPartialFile(dir));
  fs::remove_all(dir);
}

TEST(Faults, FullDiskDuringABakeLeavesNoManifestAndTheRerunEqualsACleanBake) {
  const fs::path clean = freshDir("bake_clean"), full = freshDir("bake_full");
  const std::string args = "bake --scene " + scene("roof_gallery") + " --tile-size 60 --quiet --out ";
  ASSERT_EQ(polis(args + clean.string()).exit_code, 0);
  ASSERT_TRUE(fs::exists(clean / "manifest.json")) << "manifest name changed?";

  // Tiles up to 4 KiB get written, the first larger one fails.
  const PolisRun r = polis(args + full.string(), "ulimit -f 8; ");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("File too large"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(full / "manifest.json"));
  EXPECT_FALSE(anyPartialFile(full));

  const PolisRun rerun = polis(args + full.string());
  EXPECT_EQ(rerun.exit_code, 0) << rerun.output;
  EXPECT_EQ(rerun.output.find("up to date"), std::string::npos) << rerun.output;
  const auto expected = filesUnder(clean), got = filesUnder(full);
  EXPECT_EQ(expected.size(), got.size());
  for (const auto& [name, bytes] : expected) EXPECT_TRUE(got.count(name) && got.at(name) == bytes) << name;
  fs::remove_all(clean);
  fs::remove_all(full);
}

TEST(Faults, BakeKilledHalfWayAndRerunEqualsACleanBake) {
  const fs::path clean = freshDir("kill_clean"), killed = freshDir("kill_killed");
  const std::string scene_file = scene("roof_gallery");
  ASSERT_EQ(polis("bake --scene " + scene_file + " --tile-size 60 --quiet --out " + clean.string()).exit_code, 0);
  // A first complete bake, then a forced one killed as soon as it replaces its first tile:
  // the old manifest must not survive to describe the mixed tiles.
  ASSERT_EQ(polis("bake --scene " + scene_file + " --tile-size 60 --quiet --out " + killed.string()).exit_code, 0);
  const fs::path tile_dir = killed / "tiles";
  std::map<std::string, fs::file_time_type> before;
  for (const auto& e : fs::directory_iterator(tile_dir)) before[e.path().string()] = e.last_write_time();

  std::string binary = POLIS_BINARY;
  std::vector<std::string> argv_strings{binary, "bake", "--scene", scene_file, "--tile-size", "60",
                                        "--quiet", "--force", "--out", killed.string()};
  std::vector<char*> argv;
  for (std::string& s : argv_strings) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t child = 0;
  ASSERT_EQ(posix_spawn(&child, binary.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  bool replaced = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!replaced && std::chrono::steady_clock::now() < deadline) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(tile_dir, ec)) {
      const auto it = before.find(e.path().string());
      if (it != before.end() && e.last_write_time(ec) != it->second) replaced = true;
    }
    if (!fs::exists(killed / "manifest.json")) replaced = true;  // removed first, by design
    if (!replaced) std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(replaced) << "the forced bake never started replacing tiles";
  std::printf("forced bake %s\n", WIFSIGNALED(status) ? "killed half-way" : "finished before the kill");
  if (WIFSIGNALED(status)) {
    // Killed before it finished: no manifest may describe what it left.
    EXPECT_FALSE(fs::exists(killed / "manifest.json"));
  }
  const PolisRun rerun = polis("bake --scene " + scene_file + " --tile-size 60 --quiet --out " + killed.string());
  EXPECT_EQ(rerun.exit_code, 0) << rerun.output;
  EXPECT_FALSE(anyPartialFile(killed));
  const auto expected = filesUnder(clean), got = filesUnder(killed);
  EXPECT_EQ(expected.size(), got.size());
  for (const auto& [name, bytes] : expected) EXPECT_TRUE(got.count(name) && got.at(name) == bytes) << name;
  fs::remove_all(clean);
  fs::remove_all(killed);
}

}  // namespace
