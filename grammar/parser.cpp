// Lexer and recursive-descent parser for .fgr files. Errors are reported as "expected X,
// found Y" and parsing resumes at the next rule/terminal/grammar boundary, so one run
// reports several independent mistakes. Nesting is bounded so hostile input cannot
// exhaust the stack.
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>

#include "grammar/ast.hpp"

namespace polis::grammar {
namespace {

enum class Tok {
  Ident, Number, Colour, Arrow, LBrace, RBrace, LParen, RParen, Pipe, Colon, Semi, Comma,
  Tilde, Star, Plus, Minus, Slash, Percent, Lt, Le, Gt, Ge, EqEq, Ne, AndAnd, OrOr, Bang, End
};

struct Token {
  Tok kind = Tok::End;
  std::string text;
  float value = 0;
  SourceLoc loc;
};

bool identStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool identChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool hexDigit(char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; }

std::string printable(char c) {
  if (std::isprint(static_cast<unsigned char>(c))) return std::string(1, c);
  static const char* kHex = "0123456789abcdef";
  const auto u = static_cast<unsigned char>(c);
  return std::string("\\x") + kHex[u >> 4] + kHex[u & 15];
}

std::vector<Token> lex(std::string_view s, DiagnosticSink& sink) {
  std::vector<Token> out;
  size_t i = 0;
  uint32_t line = 1, col = 1;
  auto advance = [&](size_t n) {
    for (size_t k = 0; k < n && i < s.size(); ++k, ++i) {
      if (s[i] == '\n') { ++line; col = 1; } else { ++col; }
    }
  };
  while (i < s.size()) {
    const char c = s[i];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') { advance(1); continue; }
    const SourceLoc loc{line, col};
    if (c == '/' && i + 1 < s.size() && s[i + 1] == '/') {
      while (i < s.size() && s[i] != '\n') advance(1);
      continue;
    }
    if (c == '/' && i + 1 < s.size() && s[i + 1] == '*') {
      const size_t end = s.find("*/", i + 2);
      if (end == std::string_view::npos) {
        sink.error(loc, "unterminated comment");
        break;
      }
      advance(end + 2 - i);
      continue;
    }
    Token t;
    t.loc = loc;
    if (identStart(c)) {
      size_t j = i;
      while (j < s.size() && identChar(s[j])) ++j;
      t.kind = Tok::Ident;
      t.text = std::string(s.substr(i, j - i));
      advance(j - i);
      out.push_back(std::move(t));
      continue;
    }
    if (std::isdigit(static_cast<unsigned char>(c))) {
      size_t j = i;
      while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
      if (j + 1 < s.size() && s[j] == '.' && std::isdigit(static_cast<unsigned char>(s[j + 1]))) {
        ++j;
        while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
      }
      const std::string digits(s.substr(i, j - i));
      double v = std::strtod(digits.c_str(), nullptr);
      auto unitEnds = [&](size_t k) { return k >= s.size() || !identChar(s[k]); };
      if (j + 1 < s.size() && s[j] == 'c' && s[j + 1] == 'm' && unitEnds(j + 2)) {
        v /= 100.0;
        j += 2;
      } else if (j < s.size() && s[j] == 'm' && unitEnds(j + 1)) {
        j += 1;
      }
      t.kind = Tok::Number;
      t.text = std::string(s.substr(i, j - i));
      if (!(v <= 1e9)) {
        sink.error(loc, "number '" + t.text + "' out of range");
        v = 0;
      }
      t.value = static_cast<float>(v);
      advance(j - i);
      out.push_back(std::move(t));
      continue;
    }
    if (c == '#') {
      size_t j = i + 1;
      while (j < s.size() && identChar(s[j])) ++j;
      const std::string_view body = s.substr(i + 1, j - i - 1);
      bool ok = body.size() == 6;
      for (char h : body) ok = ok && hexDigit(h);
      // A malformed colour still becomes a (black) colour token, so the parser does not
      // report a second error for the same mistake.
      t.kind = Tok::Colour;
      t.text = ok ? std::string(s.substr(i, j - i)) : "#000000";
      if (!ok) sink.error(loc, "invalid colour '" + std::string(s.substr(i, j - i)) + "' (expected #RRGGBB)");
      out.push_back(std::move(t));
      advance(j - i);
      continue;
    }
    struct Punct {
      const char* text;
      Tok kind;
    };
    static constexpr Punct kPuncts[] = {
        {"->", Tok::Arrow}, {"<=", Tok::Le}, {">=", Tok::Ge}, {"==", Tok::EqEq}, {"!=", Tok::Ne},
        {"&&", Tok::AndAnd}, {"||", Tok::OrOr}, {"{", Tok::LBrace}, {"}", Tok::RBrace},
        {"(", Tok::LParen}, {")", Tok::RParen}, {"|", Tok::Pipe}, {":", Tok::Colon},
        {";", Tok::Semi}, {",", Tok::Comma}, {"~", Tok::Tilde}, {"*", Tok::Star},
        {"+", Tok::Plus}, {"-", Tok::Minus}, {"/", Tok::Slash}, {"%", Tok::Percent},
        {"<", Tok::Lt}, {">", Tok::Gt}, {"!", Tok::Bang}};
    bool matched = false;
    for (const auto& p : kPuncts) {
      const std::string_view pt(p.text);
      if (s.substr(i, pt.size()) == pt) {
        t.kind = p.kind;
        t.text = std::string(pt);
        advance(pt.size());
        out.push_back(std::move(t));
        matched = true;
        break;
      }
    }
    if (!matched) {
      sink.error(loc, "unexpected character '" + printable(c) + "'");
      advance(1);
    }
  }
  Token end;
  end.kind = Tok::End;
  end.loc = {line, col};
  out.push_back(end);
  return out;
}

bool isKeyword(std::string_view w) {
  static constexpr std::string_view kWords[] = {"grammar", "for", "terminal", "split", "repeat",
                                                "entrances", "if", "else", "choose", "default",
                                                "true", "false"};
  for (auto k : kWords)
    if (k == w) return true;
  return false;
}

// Thrown inside the parser only, caught at the item boundary to resynchronise.
struct SyntaxFailure {};

constexpr int kMaxNesting = 48;

class Parser {
 public:
  Parser(std::vector<Token> toks, DiagnosticSink& sink) : m_toks(std::move(toks)), m_sink(sink) {}

  ast::File file() {
    ast::File f;
    while (peek().kind != Tok::End) {
      if (isWord("grammar")) {
        try {
          f.grammars.push_back(grammar());
        } catch (const SyntaxFailure&) {
          skipToGrammar();
        }
      } else {
        report("'grammar'");
        skipToGrammar();
      }
    }
    return f;
  }

 private:
  const Token& peek(size_t k = 0) const {
    return m_toks[std::min(m_pos + k, m_toks.size() - 1)];
  }
  Token take() {
    Token t = peek();
    if (m_pos < m_toks.size() - 1) ++m_pos;
    if (t.kind == Tok::LBrace) ++m_depth;
    if (t.kind == Tok::RBrace) --m_depth;
    return t;
  }
  bool isWord(std::string_view w, size_t k = 0) const {
    return peek(k).kind == Tok::Ident && peek(k).text == w;
  }
  bool accept(Tok k) {
    if (peek().kind != k) return false;
    take();
    return true;
  }
  static std::string describe(const Token& t) {
    if (t.kind == Tok::End) return "end of file";
    return "'" + t.text + "'";
  }
  void report(const std::string& expected) {
    m_sink.error(peek().loc, "expected " + expected + ", found " + describe(peek()));
  }
  [[noreturn]] void fail(const std::string& expected) {
    report(expected);
    throw SyntaxFailure{};
  }
  Token expect(Tok k, const char* what) {
    if (peek().kind != k) fail(what);
    return take();
  }
  void expectWord(std::string_view w) {
    if (!isWord(w)) fail("'" + std::string(w) + "'");
    take();
  }
  std::string name(const char* what) {
    if (peek().kind != Tok::Ident || isKeyword(peek().text)) fail(what);
    return take().text;
  }

  void skipToGrammar() {
    if (peek().kind != Tok::End) take();
    while (peek().kind != Tok::End && !isWord("grammar")) take();
    m_depth = 0;
  }
  // Resume at the next item of the enclosing grammar (whose body is at brace depth
  // `body_depth`): `Name ->` or `terminal Name {` at any depth, since neither can occur
  // inside a rule (an unclosed brace must not swallow the rest of the grammar), the
  // grammar's own closing brace, or a new grammar.
  void skipToItem(int body_depth) {
    while (peek().kind != Tok::End) {
      if (isWord("grammar") && peek(1).kind == Tok::Ident) break;
      if ((peek().kind == Tok::Ident && peek(1).kind == Tok::Arrow) ||
          (isWord("terminal") && peek(1).kind == Tok::Ident && peek(2).kind == Tok::LBrace)) {
        m_depth = body_depth;
        return;
      }
      if (peek().kind == Tok::RBrace && m_depth <= body_depth) return;
      take();
    }
    m_depth = body_depth;
  }

  ast::Grammar grammar() {
    ast::Grammar g;
    g.loc = take().loc;
    g.name = name("grammar name");
    if (isWord("for")) {
      take();
      do {
        const SourceLoc loc = peek().loc;
        if (peek().kind != Tok::Ident) fail("building class");
        g.classes.push_back({take().text, loc});
      } while (accept(Tok::Comma));
    }
    expect(Tok::LBrace, "'{'");
    const int body_depth = m_depth;
    while (peek().kind != Tok::RBrace && peek().kind != Tok::End && !(isWord("grammar") && peek(1).kind == Tok::Ident)) {
      const size_t before = m_pos;
      try {
        item(g);
      } catch (const SyntaxFailure&) {
        skipToItem(body_depth);
        if (m_pos == before) take();
      }
    }
    if (!accept(Tok::RBrace)) report("'}' closing grammar '" + g.name + "'");
    return g;
  }

  void item(ast::Grammar& g) {
    // A broken item's name is remembered so its uses do not add "undefined" errors.
    if (isWord("terminal")) {
      ast::Terminal t;
      try {
        terminal(t);
      } catch (const SyntaxFailure&) {
        if (!t.name.empty()) g.broken.push_back(t.name);
        throw;
      }
      g.terminals.push_back(std::move(t));
      return;
    }
    ast::Rule r;
    r.loc = peek().loc;
    r.name = name("rule name or 'terminal'");
    try {
      expect(Tok::Arrow, "'->'");
      r.body = body();
    } catch (const SyntaxFailure&) {
      g.broken.push_back(r.name);
      throw;
    }
    g.rules.push_back(std::move(r));
  }

  void terminal(ast::Terminal& t) {
    take();
    t.loc = peek().loc;
    t.name = name("terminal name");
    expect(Tok::LBrace, "'{'");
    while (!accept(Tok::RBrace)) {
      const SourceLoc loc = peek().loc;
      if (peek().kind != Tok::Ident) fail("terminal property or '}'");
      const std::string prop = take().text;
      if (prop == "material") {
        t.material_loc = peek().loc;
        t.material = std::string(expect(Tok::Ident, "material name").text);
      } else if (prop == "colour" || prop == "color") {
        if (peek().kind == Tok::Colour) {
          t.colour = ast::Terminal::Colour::Constant;
          t.rgb = static_cast<uint32_t>(std::strtoul(take().text.c_str() + 1, nullptr, 16));
        } else if (isWord("wall")) {
          take();
          t.colour = ast::Terminal::Colour::Wall;
        } else if (isWord("shop")) {
          take();
          t.colour = ast::Terminal::Colour::Shop;
        } else {
          fail("#RRGGBB, 'wall' or 'shop'");
        }
      } else if (prop == "depth") {
        const bool negative = accept(Tok::Minus);
        const float v = expect(Tok::Number, "depth in metres").value;
        t.depth_m = negative ? -v : v;
      } else if (prop == "asset") {
        t.asset_loc = peek().loc;
        t.asset = std::string(expect(Tok::Ident, "asset name").text);
      } else if (prop == "lit") {
        t.lit = true;
      } else if (prop == "sign") {
        t.sign = true;
      } else {
        m_sink.error(loc, "unknown terminal property '" + prop +
                              "' (expected material, colour, depth, asset, lit or sign)");
        while (peek().kind != Tok::Semi && peek().kind != Tok::RBrace && peek().kind != Tok::End) take();
        if (peek().kind == Tok::End) fail("'}'");
        accept(Tok::Semi);
        continue;
      }
      expect(Tok::Semi, "';'");
    }
  }

  struct Nest {
    explicit Nest(Parser& p) : m_p(p) {
      if (++m_p.m_nesting > kMaxNesting) {
        m_p.m_sink.error(m_p.peek().loc, "nesting deeper than " + std::to_string(kMaxNesting) + " levels");
        --m_p.m_nesting;
        throw SyntaxFailure{};
      }
    }
    ~Nest() { --m_p.m_nesting; }
    Parser& m_p;
  };

  Axis axis() {
    if (isWord("x")) { take(); return Axis::X; }
    if (isWord("y")) { take(); return Axis::Y; }
    fail("axis 'x' or 'y'");
  }

  ast::Body body() {
    Nest nest(*this);
    ast::Body b;
    b.loc = peek().loc;
    using K = ast::Body::Kind;
    if (isWord("split")) {
      take();
      b.kind = K::Split;
      expect(Tok::LParen, "'('");
      b.axis = axis();
      expect(Tok::RParen, "')'");
      expect(Tok::LBrace, "'{'");
      do b.parts.push_back(splitPart());
      while (accept(Tok::Pipe));
      expect(Tok::RBrace, "'|' or '}'");
    } else if (isWord("repeat")) {
      take();
      b.kind = K::Repeat;
      expect(Tok::LParen, "'('");
      b.axis = axis();
      expect(Tok::Comma, "','");
      b.expr = expr();
      expect(Tok::RParen, "')'");
      expect(Tok::LBrace, "'{'");
      b.parts.push_back({SizeKind::Absolute, {}, body()});
      expect(Tok::RBrace, "'}'");
    } else if (isWord("entrances")) {
      take();
      b.kind = K::Entrances;
      expect(Tok::LParen, "'('");
      b.expr = expr();
      expect(Tok::RParen, "')'");
      expect(Tok::LBrace, "'{'");
      b.parts.push_back({SizeKind::Absolute, {}, body()});
      expect(Tok::Pipe, "'|'");
      b.parts.push_back({SizeKind::Absolute, {}, body()});
      expect(Tok::RBrace, "'}'");
    } else if (isWord("if")) {
      take();
      b.kind = K::If;
      expect(Tok::LParen, "'('");
      b.expr = expr();
      expect(Tok::RParen, "')'");
      b.parts.push_back({SizeKind::Absolute, {}, body()});
      expectWord("else");
      b.parts.push_back({SizeKind::Absolute, {}, body()});
    } else if (isWord("choose")) {
      take();
      b.kind = K::Choose;
      if (isWord("per")) {
        take();
        expectWord("cell");
        b.per_cell = true;
      }
      expect(Tok::LBrace, "'{'");
      do {
        ast::Part p;
        p.size = expr();
        expect(Tok::Colon, "':'");
        p.body = body();
        b.parts.push_back(std::move(p));
      } while (accept(Tok::Pipe));
      expect(Tok::RBrace, "'|' or '}'");
    } else if (peek().kind == Tok::Ident && !isKeyword(peek().text)) {
      b.kind = K::Ref;
      b.ref = take().text;
    } else {
      fail("rule body (a name, split, repeat, entrances, if or choose)");
    }
    return b;
  }

  ast::Part splitPart() {
    ast::Part p;
    const bool relative = accept(Tok::Tilde);
    p.size = expr();
    const bool repeat = accept(Tok::Star);
    p.kind = repeat ? (relative ? SizeKind::RepeatFlexible : SizeKind::Repeat)
                    : (relative ? SizeKind::Relative : SizeKind::Absolute);
    expect(Tok::Colon, "':'");
    p.body = body();
    return p;
  }

  static ast::Expr make(ast::Expr::Kind k, std::string text, SourceLoc loc, std::vector<ast::Expr> args) {
    ast::Expr e;
    e.kind = k;
    e.text = std::move(text);
    e.loc = loc;
    e.args = std::move(args);
    return e;
  }

  ast::Expr expr() {
    Nest nest(*this);
    return orExpr();
  }
  template <class Next>
  ast::Expr binary(Next next, std::initializer_list<Tok> ops) {
    ast::Expr lhs = (this->*next)();
    for (int chain = 0;; ++chain) {
      // Left-nested chains grow the tree without growing the parser's stack; bound them
      // too, since later passes recurse over the tree.
      if (chain > 4 * kMaxNesting) {
        m_sink.error(peek().loc, "expression longer than " + std::to_string(4 * kMaxNesting) + " operators");
        throw SyntaxFailure{};
      }
      bool found = false;
      for (Tok op : ops) {
        // `3m*:` marks a repeating split part, not a multiplication.
        if (peek().kind == op && !(op == Tok::Star && peek(1).kind == Tok::Colon)) found = true;
      }
      if (!found) return lhs;
      const Token op = take();
      Nest nest(*this);
      ast::Expr rhs = (this->*next)();
      std::vector<ast::Expr> args;
      args.push_back(std::move(lhs));
      args.push_back(std::move(rhs));
      lhs = make(ast::Expr::Kind::Binary, op.text, op.loc, std::move(args));
    }
  }
  ast::Expr orExpr() { return binary(&Parser::andExpr, {Tok::OrOr}); }
  ast::Expr andExpr() { return binary(&Parser::eqExpr, {Tok::AndAnd}); }
  ast::Expr eqExpr() { return binary(&Parser::relExpr, {Tok::EqEq, Tok::Ne}); }
  ast::Expr relExpr() { return binary(&Parser::addExpr, {Tok::Lt, Tok::Le, Tok::Gt, Tok::Ge}); }
  ast::Expr addExpr() { return binary(&Parser::mulExpr, {Tok::Plus, Tok::Minus}); }
  ast::Expr mulExpr() { return binary(&Parser::unary, {Tok::Star, Tok::Slash, Tok::Percent}); }
  ast::Expr unary() {
    if (peek().kind == Tok::Minus || peek().kind == Tok::Bang) {
      const Token op = take();
      Nest nest(*this);
      std::vector<ast::Expr> args;
      args.push_back(unary());
      return make(ast::Expr::Kind::Unary, op.text, op.loc, std::move(args));
    }
    return primary();
  }
  ast::Expr primary() {
    const Token t = peek();
    if (t.kind == Tok::Number) {
      take();
      ast::Expr e = make(ast::Expr::Kind::Number, t.text, t.loc, {});
      e.value = t.value;
      return e;
    }
    if (t.kind == Tok::LParen) {
      take();
      ast::Expr e = expr();
      expect(Tok::RParen, "')'");
      return e;
    }
    if (t.kind == Tok::Ident && (t.text == "true" || t.text == "false")) {
      take();
      ast::Expr e = make(ast::Expr::Kind::Number, t.text, t.loc, {});
      e.value = t.text == "true" ? 1.0f : 0.0f;
      return e;
    }
    if (t.kind == Tok::Ident && !isKeyword(t.text)) {
      take();
      if (!accept(Tok::LParen)) return make(ast::Expr::Kind::Name, t.text, t.loc, {});
      std::vector<ast::Expr> args;
      if (!accept(Tok::RParen)) {
        do args.push_back(expr());
        while (accept(Tok::Comma));
        expect(Tok::RParen, "',' or ')'");
      }
      return make(ast::Expr::Kind::Call, t.text, t.loc, std::move(args));
    }
    fail("expression");
  }

  std::vector<Token> m_toks;
  size_t m_pos = 0;
  int m_nesting = 0;
  int m_depth = 0;  // braces taken minus braces closed
  DiagnosticSink& m_sink;
};

}  // namespace

ast::File parseGrammarFile(std::string_view text, DiagnosticSink& sink) {
  Parser parser(lex(text, sink), sink);
  return parser.file();
}

}  // namespace polis::grammar
