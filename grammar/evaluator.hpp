#pragma once
// CPU reference evaluator: the same descent, in the same float operation order, as the
// generated GLSL (glsl_codegen.hpp), so both agree except within a hair of cell edges.
#include <cstdint>

#include <glm/vec2.hpp>

#include "grammar/facade_attributes.hpp"
#include "grammar/library.hpp"

namespace polis::grammar {

struct EvalResult {
  uint32_t terminal = kTerminalNone;  // global terminal id (Library::terminals)
  glm::vec2 cell_min{0.0f};           // leaf cell, facade metres (u along wall, v up)
  glm::vec2 cell_size{0.0f};
  uint32_t cell_key = 0;              // unique per leaf cell of one facade, stable across frames
  glm::vec2 local{0.5f};              // point inside the cell, 0..1 per axis
  float depth_m = 0;                  // terminal depth: > 0 recessed, < 0 protruding
  uint32_t steps = 0;                 // nodes visited, <= kMaxEvalSteps
  bool step_bound_hit = false;        // then terminal == kTerminalNone
};

// (u, v) in metres on the facade, clamped into [0, width] x [0, height]. An unknown
// grammar id gives terminal none. Never throws.
EvalResult evaluate(const Library& library, uint32_t grammar_id, const FacadeAttributes& facade, float u, float v);

// The mutable state of the descent, exposed for tests of the building blocks.
struct EvalCell {
  glm::vec2 min{0.0f};
  glm::vec2 size{0.0f};
  float index = 0;
  float count = 1;
  uint32_t key = 0;
  float entrance_main = 0;
};

// Value of expression `e` of grammar `ir` in `cell`.
float evalExpr(const GrammarIr& ir, ExprId e, const FacadeAttributes& facade, const EvalCell& cell);

}  // namespace polis::grammar
