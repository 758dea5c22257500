// Every tests/data/grammar/{valid,invalid}/*.fgr against its .expected diagnostics. Valid
// files compile (warnings allowed), invalid ones do not. Regenerate with
// POLIS_UPDATE_GOLDENS=1 (scripts/update-goldens.sh).
#include <gtest/gtest.h>

#include <algorithm>

#include "golden.hpp"
#include "grammar/library.hpp"

namespace polis::grammar {
namespace {

const std::filesystem::path kDir = std::filesystem::path(POLIS_TEST_DATA_DIR) / "grammar";

std::vector<std::filesystem::path> cases(const char* sub) {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(kDir / sub))
    if (e.path().extension() == ".fgr") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

void run(const char* sub, bool valid) {
  const auto files = cases(sub);
  EXPECT_FALSE(files.empty());
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    const auto r = compileSources({{std::string(sub) + "/" + f.filename().string(), test::readText(f)}});
    EXPECT_EQ(r.ok, valid) << formatDiagnostics(r.diagnostics);
    test::expectGolden(formatDiagnostics(r.diagnostics), std::filesystem::path(f).replace_extension(".expected"));
  }
}

TEST(ParserGolden, ValidFiles) { run("valid", true); }
TEST(ParserGolden, InvalidFiles) {
  run("invalid", false);
  EXPECT_GE(cases("invalid").size(), 12u);
}

TEST(Parser, ErrorsAreValuesForGarbage) {
  for (const char* text : {"", "grammar", "grammar g {", "}}}}", "grammar g { A -> split(x) {",
                           "grammar g { A -> ((((((((((", "\xff\xfe\x00", "grammar g { terminal T { material"}) {
    const auto r = compileSources({{"g.fgr", text}});
    EXPECT_FALSE(r.ok) << text;
    EXPECT_FALSE(r.diagnostics.empty());
  }
}

TEST(Parser, DeepNestingIsAnErrorNotACrash) {
  std::string deep = "grammar g { A -> ";
  for (int i = 0; i < 5000; ++i) deep += "if (width > 1) ";
  const auto r = compileSources({{"g.fgr", deep + "A else A }"}});
  EXPECT_FALSE(r.ok);
  std::string expr = "grammar g { A -> split(x) { ";
  for (int i = 0; i < 5000; ++i) expr += "(";
  EXPECT_FALSE(compileSources({{"g.fgr", expr + "1: A } }"}}).ok);
  std::string chain = "grammar g { A -> split(x) { 1";
  for (int i = 0; i < 5000; ++i) chain += " + 1";
  EXPECT_FALSE(compileSources({{"g.fgr", chain + ": T } terminal T { material wall; } }"}}).ok);
}

TEST(Parser, DiagnosticsAreCappedPerFile) {
  std::string many = "grammar g {\n";
  for (int i = 0; i < 500; ++i) many += "  R" + std::to_string(i) + " -> split(x) { 1m Wall }\n";
  const auto r = compileSources({{"g.fgr", many + "}"}});
  EXPECT_LE(r.diagnostics.size(), DiagnosticSink::kMaxPerFile + 1);
}

}  // namespace
}  // namespace polis::grammar
