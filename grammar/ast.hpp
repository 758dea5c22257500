#pragma once
// Parse tree of a .fgr file: names unresolved, every element with its source location.
// Internal to the compiler (parser.cpp fills it, compiler.cpp checks and lowers it to IR).
#include <cstdint>
#include <string>
#include <vector>

#include "grammar/compile_diagnostics.hpp"
#include "grammar/ir.hpp"

namespace polis::grammar::ast {

struct Expr {
  enum class Kind { Number, Name, Unary, Binary, Call } kind = Kind::Number;
  float value = 0;
  std::string text;  // name, operator or function
  std::vector<Expr> args;
  SourceLoc loc;
};

struct Part;

struct Body {
  enum class Kind { Ref, Split, Repeat, Entrances, If, Choose } kind = Kind::Ref;
  std::string ref;  // Ref: rule or terminal name
  Axis axis = Axis::X;
  bool per_cell = false;
  Expr expr;  // repeat size, door width, condition
  std::vector<Part> parts;
  SourceLoc loc;
};

struct Part {
  SizeKind kind = SizeKind::Absolute;
  Expr size;
  Body body;
};

struct Terminal {
  std::string name;
  SourceLoc loc;
  std::string material = "wall";
  SourceLoc material_loc;
  enum class Colour { Default, Constant, Wall, Shop } colour = Colour::Default;
  uint32_t rgb = 0;  // sRGB 0xRRGGBB for Constant
  float depth_m = 0;
  std::string asset;
  SourceLoc asset_loc;
  bool lit = false;
  bool sign = false;
};

struct Rule {
  std::string name;
  SourceLoc loc;
  Body body;
};

struct NameAt {
  std::string name;
  SourceLoc loc;
};

struct Grammar {
  std::string name;
  SourceLoc loc;
  std::vector<NameAt> classes;  // may include "default"
  std::vector<Rule> rules;
  std::vector<Terminal> terminals;
  std::vector<std::string> broken;  // rules and terminals that failed to parse
};

struct File {
  std::vector<Grammar> grammars;
};

}  // namespace polis::grammar::ast

namespace polis::grammar {
// Syntax only; errors go to `sink` and parsing resumes at the next rule, terminal or grammar.
ast::File parseGrammarFile(std::string_view text, DiagnosticSink& sink);
}  // namespace polis::grammar
