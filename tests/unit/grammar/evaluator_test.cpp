// The CPU reference evaluator on hand-made frames: split arithmetic, repeat counts, entrance
// placement with clamping and merging, storey index, choose determinism, conditions, bounds.
#include <gtest/gtest.h>

#include <set>

#include "grammar/pcg_hash.hpp"
#include "test_util.hpp"

namespace polis::grammar {
namespace {

using test::compile;
using test::terminalAt;
using test::wall;

constexpr const char* kTerminals = R"(
  terminal A { material wall; } terminal B { material brick; } terminal C { material glass; }
  terminal D { material door; })";

std::string grammar(const std::string& rules) { return "grammar g {\n" + rules + kTerminals + "\n}\n"; }

TEST(Split, AbsoluteAndRelativeParts) {
  // 10 m: 2 m absolute, the remaining 8 m split 1:3.
  const auto lib = compile(grammar("F -> split(x) { 2m: A | ~1: B | ~3: C }"));
  const auto f = wall(10, 3);
  auto r = evaluate(lib, 0, f, 1.0f, 1);
  EXPECT_EQ(lib.terminals[r.terminal].name, "A");
  EXPECT_FLOAT_EQ(r.cell_size.x, 2.0f);
  r = evaluate(lib, 0, f, 3.0f, 1);
  EXPECT_EQ(lib.terminals[r.terminal].name, "B");
  EXPECT_FLOAT_EQ(r.cell_min.x, 2.0f);
  EXPECT_FLOAT_EQ(r.cell_size.x, 2.0f);
  r = evaluate(lib, 0, f, 9.9f, 1);
  EXPECT_EQ(lib.terminals[r.terminal].name, "C");
  EXPECT_FLOAT_EQ(r.cell_min.x, 4.0f);
  EXPECT_FLOAT_EQ(r.cell_size.x, 6.0f);
  EXPECT_FLOAT_EQ(r.cell_size.y, 3.0f);
  EXPECT_NEAR(r.local.x, 5.9f / 6.0f, 1e-6f);
  EXPECT_NEAR(r.local.y, 1.0f / 3.0f, 1e-6f);
}

TEST(Split, OverfullAbsolutePartsShrinkProportionally) {
  const auto lib = compile(grammar("F -> split(y) { 3m: A | 1m: B | ~1: C }"));
  const auto r = evaluate(lib, 0, wall(5, 2), 1, 1.7f);
  EXPECT_EQ(lib.terminals[r.terminal].name, "B");
  EXPECT_FLOAT_EQ(r.cell_min.y, 1.5f);
  EXPECT_FLOAT_EQ(r.cell_size.y, 0.5f);
  EXPECT_EQ(terminalAt(lib, wall(5, 2), 1, 1.99f), "B");  // C got nothing
}

TEST(Split, OnlyAbsolutePartsStretchToFill) {
  auto r = compileSources({{"t.fgr", grammar("F -> split(x) { 1m: A | 3m: B }")}});
  ASSERT_TRUE(r.ok);
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_NE(r.diagnostics[0].message.find("no flexible part"), std::string::npos);
  const auto e = evaluate(r.library, 0, wall(8, 3), 7, 1);
  EXPECT_FLOAT_EQ(e.cell_min.x, 2.0f);
  EXPECT_FLOAT_EQ(e.cell_size.x, 6.0f);
}

TEST(Split, FlexibleRepeatStretchesCopiesWithTheWeights) {
  // 10 m, ~2m* with margins ~1 each: n = floor(10 / 2) = 5, unit = 10 / (5*2 + 2).
  const auto lib = compile(grammar("F -> split(x) { ~1: A | ~2m*: B | ~1: A }"));
  const float unit = 10.0f / 12.0f;
  std::set<uint32_t> keys;
  for (int k = 0; k < 5; ++k) {
    const float u = unit + (static_cast<float>(k) + 0.5f) * 2 * unit;
    const auto r = evaluate(lib, 0, wall(10, 3), u, 1);
    EXPECT_EQ(lib.terminals[r.terminal].name, "B");
    EXPECT_NEAR(r.cell_size.x, 2 * unit, 1e-5f);
    EXPECT_NEAR(r.cell_min.x, unit + static_cast<float>(k) * 2 * unit, 1e-5f);
    keys.insert(r.cell_key);
  }
  EXPECT_EQ(keys.size(), 5u);
  EXPECT_EQ(terminalAt(lib, wall(10, 3), 0.5f, 1), "A");
  // Narrower than one copy: still one (stretched) copy.
  const auto r = evaluate(lib, 0, wall(1.5f, 3), 0.75f, 1);
  EXPECT_EQ(lib.terminals[r.terminal].name, "B");
  EXPECT_NEAR(r.cell_size.x, 1.5f * 2 / 4, 1e-6f);
}

TEST(Split, ExactRepeatLeavesTheRestToRelativeParts) {
  // 10 m: 1 m fixed, 3m* gives floor(9/3) = 3 exact copies, nothing left for ~1.
  // 11 m: 3 copies, 1 m left for the relative part.
  const auto lib = compile(grammar("F -> split(x) { 1m: A | 3m*: B | ~1: C }"));
  auto r = evaluate(lib, 0, wall(11, 3), 5.5f, 1);
  EXPECT_EQ(lib.terminals[r.terminal].name, "B");
  EXPECT_FLOAT_EQ(r.cell_size.x, 3.0f);
  EXPECT_FLOAT_EQ(r.cell_min.x, 4.0f);
  r = evaluate(lib, 0, wall(11, 3), 10.5f, 1);
  EXPECT_EQ(lib.terminals[r.terminal].name, "C");
  EXPECT_FLOAT_EQ(r.cell_size.x, 1.0f);
  // Too narrow for a copy: zero copies, the relative part takes the rest.
  r = evaluate(lib, 0, wall(3, 3), 2, 1);
  EXPECT_EQ(lib.terminals[r.terminal].name, "C");
  EXPECT_FLOAT_EQ(r.cell_size.x, 2.0f);
}

TEST(Split, IndexAndCount) {
  const auto lib = compile(grammar(
      "F -> split(x) { 1m: A | ~1m*: G | 1m: A }\n"
      "G -> if (index == 0) B else if (index == count - 1) C else D"));
  const auto f = wall(6, 3);  // 4 copies of 1 m
  EXPECT_EQ(terminalAt(lib, f, 1.5f, 1), "B");
  EXPECT_EQ(terminalAt(lib, f, 2.5f, 1), "D");
  EXPECT_EQ(terminalAt(lib, f, 4.5f, 1), "C");
  EXPECT_EQ(terminalAt(lib, f, 5.5f, 1), "A");
}

TEST(Repeat, CountIsRoundedExtentOverSize) {
  const auto lib = compile(grammar("F -> repeat(x, 3m) { G }\nG -> if (count == 3) A else B"));
  // 10 / 3 = 3.33 -> 3 cells of 3.333 m; 10.6 / 3 = 3.53 -> 4; 1 / 3 -> at least 1.
  auto r = evaluate(lib, 0, wall(10, 3), 9.9f, 1);
  EXPECT_EQ(lib.terminals[r.terminal].name, "A");
  EXPECT_NEAR(r.cell_size.x, 10.0f / 3, 1e-6f);
  EXPECT_NEAR(r.cell_min.x, 20.0f / 3, 1e-5f);
  EXPECT_EQ(terminalAt(lib, wall(10.6f, 3), 1, 1), "B");
  r = evaluate(lib, 0, wall(1, 3), 0.5f, 1);
  EXPECT_FLOAT_EQ(r.cell_size.x, 1.0f);
}

TEST(Attributes, FloorIsTheStoreyOfTheCellCentre) {
  const auto lib = compile(grammar(
      "F -> split(y) { 1m: G | ~1: G | 0.5m: G }\n"
      "G -> if (floor == 0) A else if (floor == 1) B else if (floor == 3) C else D"));
  const auto f = wall(5, 12, 4);  // storeys of 3 m
  EXPECT_EQ(terminalAt(lib, f, 1, 0.5f), "A");   // centre 0.5 m
  EXPECT_EQ(terminalAt(lib, f, 1, 5.0f), "D");   // centre 6.25 m: storey 2
  EXPECT_EQ(terminalAt(lib, f, 1, 11.9f), "C");  // centre 11.75 m: storey 3
  // Storey-height cells from a repeat over `storey`.
  const auto lib2 = compile(grammar("F -> repeat(y, storey) { G }\nG -> if (floor == index) A else B"));
  for (float v = 0.1f; v < 12; v += 0.5f) EXPECT_EQ(terminalAt(lib2, f, 1, v), "A") << v;
}

TEST(Attributes, ClassShopMaterialConditions) {
  const auto lib = compile(grammar(
      "F -> if (class == retail && shop != none) A else if (shop == bakery || material == brick) B else C"));
  auto f = wall(5, 3);
  EXPECT_EQ(terminalAt(lib, f, 1, 1), "C");
  f.material = WallMaterial::Brick;
  EXPECT_EQ(terminalAt(lib, f, 1, 1), "B");
  f.building_class = BuildingClass::Retail;
  f.shop_kind = 2;  // bakery
  EXPECT_EQ(terminalAt(lib, f, 1, 1), "A");
}

TEST(Attributes, ArithmeticAndFunctions) {
  const auto lib = compile(grammar("F -> split(x) { min(2m, width * 0.1) + 1 % 3: A | ~1: B }"));
  EXPECT_FLOAT_EQ(evaluate(lib, 0, wall(10, 3), 0.5f, 1).cell_size.x, 2.0f);  // 1 + 1
  EXPECT_FLOAT_EQ(evaluate(lib, 0, wall(40, 3), 0.5f, 1).cell_size.x, 3.0f);  // 2 + 1
}

TEST(Entrances, DoorsCentredClampedAndMerged) {
  const auto lib = compile(grammar(
      "F -> entrances(2m) { G | H }\n"
      "G -> if (entrance_main) D else C\n"
      "H -> if (entrance) B else A"));
  auto f = wall(20, 3);
  f.entrance_count = 4;
  f.entrance_u = {0.3f, 8.0f, 8.5f, 19.5f};
  f.entrance_main_mask = 0b0100;  // the third one is main
  // First door clamped to [0, 2], last to [18, 20], the middle two merged into [7, 9.5].
  auto r = evaluate(lib, 0, f, 0.1f, 1);
  EXPECT_EQ(lib.terminals[r.terminal].name, "C");
  EXPECT_FLOAT_EQ(r.cell_min.x, 0.0f);
  EXPECT_FLOAT_EQ(r.cell_size.x, 2.0f);
  r = evaluate(lib, 0, f, 9.4f, 1);
  EXPECT_EQ(lib.terminals[r.terminal].name, "D");
  EXPECT_FLOAT_EQ(r.cell_min.x, 7.0f);
  EXPECT_FLOAT_EQ(r.cell_size.x, 2.5f);
  r = evaluate(lib, 0, f, 19.9f, 1);
  EXPECT_EQ(lib.terminals[r.terminal].name, "C");
  EXPECT_FLOAT_EQ(r.cell_min.x, 18.0f);
  r = evaluate(lib, 0, f, 5, 1);
  EXPECT_EQ(lib.terminals[r.terminal].name, "A");
  EXPECT_FLOAT_EQ(r.cell_min.x, 2.0f);
  EXPECT_FLOAT_EQ(r.cell_size.x, 5.0f);
  EXPECT_EQ(evaluate(lib, 0, f, 12, 1).cell_min.x, 9.5f);
  // Entrances only count in the cell they lie in.
  const auto lib2 = compile(grammar("F -> split(x) { ~1: G | ~1: G }\nG -> entrances(1m) { D | A }"));
  f.entrance_count = 1;
  f.entrance_u = {9.9f, 0, 0, 0};
  r = evaluate(lib2, 0, f, 9.5f, 1);
  EXPECT_EQ(lib2.terminals[r.terminal].name, "D");
  EXPECT_FLOAT_EQ(r.cell_min.x, 9.0f);  // clamped into [0, 10]
  EXPECT_EQ(terminalAt(lib2, f, 10.2f, 1), "A");
}

TEST(Choose, PerBuildingIsConstantPerCellVaries) {
  // Bottom row: one choice per building; top row: one per cell.
  const auto lib = compile(grammar(
      "F -> split(x) { ~1m*: G }\n"
      "G -> split(y) { ~1: choose { 1: A | 1: B } | ~1: choose per cell { 1: C | 1: D } }"));
  std::set<std::string> per_building;
  for (uint32_t seed = 0; seed < 16; ++seed) {
    auto f = wall(40, 2);
    f.seed = seed;
    std::set<std::string> bottom, top;
    for (int i = 0; i < 40; ++i) {
      const float u = static_cast<float>(i) + 0.5f;
      bottom.insert(terminalAt(lib, f, u, 0.5f));
      top.insert(terminalAt(lib, f, u, 1.5f));
      EXPECT_EQ(terminalAt(lib, f, u, 1.5f), terminalAt(lib, f, u + 0.3f, 1.9f));  // same cell, same pick
    }
    EXPECT_EQ(bottom.size(), 1u);
    EXPECT_EQ(top.size(), 2u);
    per_building.insert(*bottom.begin());
  }
  EXPECT_EQ(per_building.size(), 2u);  // different buildings differ
}

TEST(Choose, HashIsThePublishedPcg) {
  EXPECT_EQ(pcgHash(0u), 129708002u);
  EXPECT_EQ(chooseHash(1, 2, 3), pcgHash(1u ^ pcgHash(2u ^ pcgHash(3u))));
}

TEST(Evaluate, PointsOutsideClampAndUnknownGrammarIsNone) {
  const auto lib = compile(grammar("F -> split(x) { ~1: A | ~1: B }"));
  EXPECT_EQ(terminalAt(lib, wall(4, 3), -5, -5), "A");
  EXPECT_EQ(terminalAt(lib, wall(4, 3), 50, 50), "B");
  EXPECT_EQ(evaluate(lib, 7, wall(4, 3), 1, 1).terminal, kTerminalNone);
}

TEST(Evaluate, StepBoundIsReportedAsNone) {
  // Valid grammars cannot hit the bound (the compiler rejects deep ones), so corrupt one.
  auto lib = compile(grammar("F -> if (width > 0) G else A\nG -> if (width > 0) B else A"));
  auto& nodes = lib.grammars[0].ir.nodes;
  for (auto& n : nodes)
    if (n.kind == NodeKind::If) n.parts[0].child = lib.grammars[0].ir.root;
  const auto r = evaluate(lib, 0, wall(4, 3), 1, 1);
  EXPECT_TRUE(r.step_bound_hit);
  EXPECT_EQ(r.terminal, kTerminalNone);
  EXPECT_EQ(r.steps, kMaxEvalSteps);
}

TEST(Evaluate, CellKeysDifferAcrossLeaves) {
  const auto lib = compile(grammar("F -> repeat(y, 1m) { G }\nG -> repeat(x, 1m) { A }"));
  std::set<uint32_t> keys;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      keys.insert(evaluate(lib, 0, wall(10, 10), static_cast<float>(i) + 0.5f, static_cast<float>(j) + 0.5f).cell_key);
  EXPECT_EQ(keys.size(), 100u);
}

}  // namespace
}  // namespace polis::grammar
