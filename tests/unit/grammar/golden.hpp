#pragma once
// Compares text with a golden file; POLIS_UPDATE_GOLDENS=1 rewrites the file instead.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace polis::grammar::test {

inline std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void expectGolden(const std::string& actual, const std::filesystem::path& golden) {
  if (const char* u = std::getenv("POLIS_UPDATE_GOLDENS"); u && std::string(u) == "1") {
    std::ofstream(golden, std::ios::binary) << actual;
    return;
  }
  ASSERT_TRUE(std::filesystem::exists(golden)) << golden << " missing; run scripts/update-goldens.sh";
  EXPECT_EQ(actual, readText(golden)) << "golden " << golden;
}

}  // namespace polis::grammar::test
