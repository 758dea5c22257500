// Files written aside and renamed: a file size limit (RLIMIT_FSIZE, a full disk's stand-in),
// an unwritable folder or a failed writer leave the previous file whole and no temporary.
#include "support/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace polis {
namespace {

namespace fs = std::filesystem;

std::string readAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("polis-atomic-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Only `file` itself in the folder: no temporary left behind.
  std::vector<std::string> folderNames() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) names.push_back(entry.path().filename());
    return names;
  }

  fs::path dir_;
};

TEST_F(AtomicFile, WritesAndReplacesInPlaceCreatingTheFolder) {
  const fs::path file = dir_ / "sub" / "report.json";
  EXPECT_EQ(writeFileAtomically(file, std::string_view("first\n")), "");
  EXPECT_EQ(readAll(file), "first\n");
  EXPECT_EQ(writeFileAtomically(file, std::string_view("second, longer\n")), "");
  EXPECT_EQ(readAll(file), "second, longer\n");
  std::size_t entries = 0;
  for (const auto& entry : fs::directory_iterator(dir_ / "sub")) entries += entry.is_regular_file();
  EXPECT_EQ(entries, 1u);
}

TEST_F(AtomicFile, TemporaryKeepsTheExtensionAndIsUniquePerCall) {
  const fs::path a = temporaryPathFor(dir_ / "view.png"), b = temporaryPathFor(dir_ / "view.png");
  EXPECT_NE(a, b);
  EXPECT_EQ(a.extension(), ".png");
  EXPECT_EQ(a.parent_path(), dir_);
  EXPECT_EQ(a.filename().string()[0], '.');
}

TEST_F(AtomicFile, SizeLimitLeavesTheOldFileAndSaysWhy) {
  const fs::path file = dir_ / "tile.ptile";
  ASSERT_EQ(writeFileAtomically(file, std::string_view("old tile")), "");
  // In a child: the limit and the ignored signal stay out of this process.
  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(pipe_fds[0]);
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    const std::vector<uint8_t> big(64 * 1024, 7);
    const std::string error = writeFileAtomically(file, big);
    (void)!::write(pipe_fds[1], error.data(), error.size());
    ::_exit(0);
  }
  ::close(pipe_fds[1]);
  std::string error;
  char buffer[512];
  for (ssize_t n; (n = ::read(pipe_fds[0], buffer, sizeof buffer)) > 0;) error.append(buffer, size_t(n));
  ::close(pipe_fds[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_NE(error.find(file.string()), std::string::npos) << error;
  EXPECT_NE(error.find("File too large"), std::string::npos) << error;
  EXPECT_EQ(readAll(file), "old tile");
  EXPECT_EQ(folderNames(), std::vector<std::string>{"tile.ptile"});
}

TEST_F(AtomicFile, UnwritableFolderIsReported) {
  // A regular file where the folder should be.
  ASSERT_EQ(writeFileAtomically(dir_ / "blocker", std::string_view("x")), "");
  const std::string error = writeFileAtomically(dir_ / "blocker" / "out.png", std::string_view("y"));
  EXPECT_NE(error.find("out.png"), std::string::npos) << error;
  EXPECT_NE(error.find("folder"), std::string::npos) << error;
}

TEST_F(AtomicFile, FailedWriterDiscardsItsTemporary) {
  const fs::path file = dir_ / "image.png";
  const fs::path temporary = temporaryPathFor(file);
  std::ofstream(temporary) << "half an image";
  discardFile(temporary);
  EXPECT_TRUE(folderNames().empty());
  // A committed temporary becomes the file.
  std::ofstream(temporary) << "whole image";
  EXPECT_EQ(commitFile(temporary, file), "");
  EXPECT_EQ(readAll(file), "whole image");
  EXPECT_EQ(folderNames(), std::vector<std::string>{"image.png"});
}

}  // namespace
}  // namespace polis
