#pragma once
// Compiles grammar source text for a test; fails the test on any error.
#include <gtest/gtest.h>

#include "grammar/evaluator.hpp"
#include "grammar/library.hpp"

namespace polis::grammar::test {

inline Library compile(const std::string& text) {
  auto r = compileSources({{"test.fgr", text}});
  EXPECT_TRUE(r.ok) << formatDiagnostics(r.diagnostics);
  return std::move(r.library);
}

inline FacadeAttributes wall(float w, float h, float levels = 1) {
  FacadeAttributes f;
  f.width_m = w;
  f.height_m = h;
  f.levels = levels;
  f.seed = 7;
  return f;
}

inline std::string terminalAt(const Library& lib, const FacadeAttributes& f, float u, float v, uint32_t grammar = 0) {
  return lib.terminals[evaluate(lib, grammar, f, u, v).terminal].name;
}

}  // namespace polis::grammar::test
