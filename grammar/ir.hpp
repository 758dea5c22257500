#pragma once
// The compiled form of a facade grammar, shared by the CPU evaluator and the GLSL generator.
// A grammar is a DAG of nodes (a rule's body and every construct inlined in it are nodes;
// rule references are resolved to the referenced rule's root node, so aliases cost nothing).
// Expressions are small trees in a per-grammar pool. Ids are typed so a NodeId cannot be
// passed where an ExprId is meant; they index the pools of their own grammar.
#include <cstdint>
#include <string>
#include <vector>

#include "grammar/compile_diagnostics.hpp"
#include "grammar/facade_attributes.hpp"

namespace polis::grammar {

template <class Tag>
struct Id {
  static constexpr uint32_t kInvalid = 0xFFFFFFFFu;
  uint32_t value = kInvalid;
  constexpr bool valid() const { return value != kInvalid; }
  friend constexpr bool operator==(Id a, Id b) { return a.value == b.value; }
};
using NodeId = Id<struct NodeTag>;
using ExprId = Id<struct ExprTag>;
using TerminalId = Id<struct TerminalTag>;  // global across the Library (0 = none)

// Inputs an expression can read. Cell attributes refer to the cell the node is evaluated in.
enum class Attribute : uint32_t {
  Width, Height,              // current cell, metres
  FacadeWidth, FacadeHeight,  // whole wall, metres
  Storey,                     // facade height / max(levels, 1)
  Levels,
  Floor,                      // storey index of the cell centre, 0-based
  Index, Count,               // cell position within its enclosing split/repeat/entrances
  Entrance,                   // 1 when an entrance u lies in [cell x, cell x + width)
  EntranceMain,               // 1 inside an entrances() door segment of an entrance=main
  // The wall attributes of grammar/wall_attribute_table.hpp, in table order (Class, Shop,
  // Material, ...): kFirstWallAttribute + the table index.
#define POLIS_WALL_ATTRIBUTE_ENUMERATOR(E, ...) E,
  POLIS_WALL_ATTRIBUTES(POLIS_WALL_ATTRIBUTE_ENUMERATOR)
#undef POLIS_WALL_ATTRIBUTE_ENUMERATOR
};
inline constexpr uint32_t kFirstWallAttribute = static_cast<uint32_t>(Attribute::EntranceMain) + 1;
inline constexpr uint32_t kAttributeCount = kFirstWallAttribute + kWallAttributeCount;

// The table index of a wall attribute; -1 for the others.
inline int wallAttributeIndex(Attribute a) {
  const auto i = static_cast<uint32_t>(a);
  return i >= kFirstWallAttribute && i < kAttributeCount ? int(i - kFirstWallAttribute) : -1;
}

enum class ExprOp : uint32_t {
  Constant, Attr,
  Neg, Not,
  Add, Sub, Mul, Div, Mod,
  Lt, Le, Gt, Ge, Eq, Ne, And, Or,
  Min, Max, Floor, Ceil, Abs,  // Floor/Ceil/Abs use only `a`
};

// Every value is a float; comparisons and logic give 0 or 1 and treat non-zero as true.
struct ExprNode {
  ExprOp op = ExprOp::Constant;
  float constant = 0;
  Attribute attr = Attribute::Width;
  ExprId a, b;
};

enum class NodeKind : uint32_t { Split, Repeat, Entrances, If, Choose, Terminal };
enum class Axis : uint32_t { X, Y };

// How a split part claims space (see docs/grammar.md, "Split arithmetic").
enum class SizeKind : uint32_t {
  Absolute,        // `4m:`   metres
  Relative,        // `~2:`   weight of the space left after absolute and repeat parts
  Repeat,          // `3m*:`  floor(free / size) exact copies, leftover to relative parts
  RepeatFlexible,  // `~3m*:` max(1, floor(free / size)) copies stretched with the weights
};

struct Part {
  SizeKind kind = SizeKind::Absolute;
  ExprId size;  // split: size or weight; choose: weight; unused otherwise
  NodeId child;
};

// Per kind:
//   Split:     axis, parts (at most one Repeat/RepeatFlexible)
//   Repeat:    axis, expr = cell size, parts[0] = the repeated child
//   Entrances: expr = door width, parts[0] = door child, parts[1] = rest child
//   If:        expr = condition, parts[0] = then, parts[1] = else
//   Choose:    per_cell, parts = alternatives with weights
//   Terminal:  terminal
struct Node {
  NodeKind kind = NodeKind::Terminal;
  Axis axis = Axis::X;
  bool per_cell = false;
  ExprId expr;
  TerminalId terminal;
  std::vector<Part> parts;
  SourceLoc loc;
  std::string rule;  // name of the rule whose body this node is, empty for inline nodes
};

struct GrammarIr {
  std::string name;
  std::string file;
  NodeId root;  // body of the grammar's first rule
  std::vector<Node> nodes;
  std::vector<ExprNode> exprs;
  const Node& node(NodeId id) const { return nodes[id.value]; }
  const ExprNode& expr(ExprId id) const { return exprs[id.value]; }
};

// Descent bound shared with the GLSL loop: every valid grammar's deepest path is shorter
// (checked at compile time), so hitting it means a bug, reported as terminal 0.
inline constexpr uint32_t kMaxEvalSteps = 64;

}  // namespace polis::grammar
