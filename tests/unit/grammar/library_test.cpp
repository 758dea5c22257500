// The shipped grammar library (grammar/library/*.fgr): compiles cleanly, serves every class,
// and every grammar resolves every point of walls of many sizes within the step bound.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "grammar/evaluator.hpp"
#include "grammar/library.hpp"

namespace polis::grammar {
namespace {

const std::filesystem::path kLibraryDir = std::filesystem::path(POLIS_SOURCE_DIR) / "grammar" / "library";

const LibraryResult& shipped() {
  static const LibraryResult r = loadLibrary({kLibraryDir});
  return r;
}

TEST(ShippedLibrary, CompilesWithoutDiagnostics) {
  const auto& r = shipped();
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(formatDiagnostics(r.diagnostics), "");
  EXPECT_GE(r.library.grammars.size(), 5u);
}

TEST(ShippedLibrary, EveryClassHasAGrammarOfItsOwnOrTheDefault) {
  const auto& lib = shipped().library;
  ASSERT_FALSE(lib.grammars.empty());
  EXPECT_EQ(lib.grammars[lib.grammarForClass(BuildingClass::Residential)].ir.name, "residential");
  EXPECT_EQ(lib.grammars[lib.grammarForClass(BuildingClass::Retail)].ir.name, "commercial");
  EXPECT_EQ(lib.grammars[lib.grammarForClass(BuildingClass::Church)].ir.name, "church");
  EXPECT_EQ(lib.grammars[lib.grammarForClass(BuildingClass::Industrial)].ir.name, "industrial");
  EXPECT_EQ(lib.grammars[lib.grammarForClass(BuildingClass::Shed)].ir.name, "outbuilding");
  EXPECT_EQ(lib.grammars[lib.grammarForClass(BuildingClass::Other)].ir.name, "plain");
  for (uint32_t c = 0; c < kBuildingClassCount; ++c)
    EXPECT_LT(lib.grammarForClass(static_cast<BuildingClass>(c)), lib.grammars.size());
}

FacadeAttributes facade(float w, float h, float levels, BuildingClass c, uint32_t shop = 0) {
  FacadeAttributes f;
  f.width_m = w;
  f.height_m = h;
  f.levels = levels;
  f.seed = 0x1234u + static_cast<uint32_t>(w * 10);
  f.building_class = c;
  f.shop_kind = shop;
  if (w > 6) {
    f.entrance_count = 2;
    f.entrance_u = {w * 0.3f, w * 0.3f + 0.5f, 0, 0};  // overlapping doors merge
    f.entrance_main_mask = 1;
  }
  return f;
}

TEST(ShippedLibrary, EveryGrammarResolvesGridsOnManyWallSizes) {
  const auto& lib = shipped().library;
  const float widths[] = {0.5f, 1.9f, 2.4f, 5.0f, 9.7f, 23.0f, 61.0f};
  const float heights[] = {1.0f, 2.4f, 3.2f, 6.5f, 13.0f, 22.0f};
  for (uint32_t g = 0; g < lib.grammars.size(); ++g) {
    std::set<uint32_t> terminals;
    for (float w : widths)
      for (float h : heights) {
        const float levels = std::max(1.0f, std::round(h / 3.2f));
        const auto f = facade(w, h, levels, lib.grammars[g].classes.empty() ? BuildingClass::Other : lib.grammars[g].classes[0], 2);
        for (int i = 0; i <= 24; ++i)
          for (int j = 0; j <= 24; ++j) {
            const auto r = evaluate(lib, g, f, w * static_cast<float>(i) / 24.0f, h * static_cast<float>(j) / 24.0f);
            ASSERT_FALSE(r.step_bound_hit) << lib.grammars[g].ir.name << " " << w << "x" << h;
            ASSERT_NE(r.terminal, kTerminalNone);
            ASSERT_EQ(lib.terminals[r.terminal].grammar, g);
            ASSERT_GE(r.cell_size.x, 0.0f);
            ASSERT_GE(r.cell_size.y, 0.0f);
            terminals.insert(r.terminal);
          }
      }
    EXPECT_GE(terminals.size(), 2u) << lib.grammars[g].ir.name;
  }
}

TEST(ShippedLibrary, NarrowAndLowWallsArePlainWall) {
  const auto& lib = shipped().library;
  for (uint32_t g = 0; g < lib.grammars.size(); ++g)
    for (auto [w, h] : {std::pair{1.8f, 9.0f}, std::pair{12.0f, 1.7f}, std::pair{1.2f, 1.2f}}) {
      const auto f = facade(w, h, 1, BuildingClass::Residential);
      for (int i = 0; i <= 10; ++i) {
        const auto r = evaluate(lib, g, f, w * static_cast<float>(i) / 10.0f, h * 0.5f);
        const auto& t = lib.terminals[r.terminal];
        EXPECT_EQ(t.asset, 0u) << lib.grammars[g].ir.name << " " << t.name;
        EXPECT_EQ(t.flags & kTerminalFlagLit, 0u) << lib.grammars[g].ir.name << " " << t.name;
        EXPECT_FLOAT_EQ(r.cell_size.x, w);
      }
    }
}

TEST(ShippedLibrary, ResidentialWindowsHavePlausibleSizes) {
  const auto& lib = shipped().library;
  const uint32_t g = *lib.grammarIdByName("residential");
  const auto f = facade(14.0f, 16.5f, 5, BuildingClass::Residential);
  int windows = 0;
  for (int i = 0; i <= 140; ++i)
    for (int j = 0; j <= 165; ++j) {
      const auto r = evaluate(lib, g, f, static_cast<float>(i) * 0.1f, static_cast<float>(j) * 0.1f);
      if (lib.terminals[r.terminal].name != "Window") continue;
      ++windows;
      EXPECT_NEAR(r.cell_size.x, 1.2f, 1e-4f);
      EXPECT_GE(r.cell_size.y, 1.3f);
      EXPECT_LE(r.cell_size.y, 1.6f + 1e-4f);
    }
  EXPECT_GT(windows, 100);
}

}  // namespace
}  // namespace polis::grammar
