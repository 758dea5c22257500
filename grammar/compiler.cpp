// Semantic checks and lowering: names resolved to typed ids, enum names in comparisons
// resolved by the attribute they are compared with, rule cycles and over-deep descents
// rejected, suspicious sizes reported, unused rules and terminals warned about.
#include "grammar/compiler.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <set>

#include "grammar/shop_kinds.hpp"

namespace polis::grammar {
namespace {

struct AttrName {
  std::string_view name;
  Attribute attr;
};
constexpr AttrName kAttributes[] = {
    {"width", Attribute::Width},           {"height", Attribute::Height},
    {"facade_width", Attribute::FacadeWidth}, {"facade_height", Attribute::FacadeHeight},
    {"storey", Attribute::Storey},         {"levels", Attribute::Levels},
    {"floor", Attribute::Floor},           {"index", Attribute::Index},
    {"count", Attribute::Count},           {"entrance", Attribute::Entrance},
    {"entrance_main", Attribute::EntranceMain},
};

std::optional<Attribute> attributeFromName(std::string_view n) {
  for (const auto& a : kAttributes)
    if (a.name == n) return a.attr;
  for (uint32_t i = 0; i < kWallAttributeCount; ++i)
    if (kWallAttributes[i].name == n) return static_cast<Attribute>(kFirstWallAttribute + i);
  return std::nullopt;
}

glm::vec3 srgbToLinear(uint32_t rgb) {
  auto ch = [](uint32_t v) {
    const float c = static_cast<float>(v) / 255.0f;
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
  };
  return {ch((rgb >> 16) & 255u), ch((rgb >> 8) & 255u), ch(rgb & 255u)};
}

// Plausible central-European defaults when a terminal names a material but no colour.
uint32_t defaultSrgb(Material m) {
  switch (m) {
    case Material::Plaster: return 0xd8cfc0;
    case Material::Brick: return 0x9a4a35;
    case Material::Stone: return 0xb8ab92;
    case Material::Concrete: return 0x9c9a94;
    case Material::Glass: return 0x2a3a48;
    case Material::Frame: return 0xe8e6e0;
    case Material::Wood: return 0x6b4a2e;
    case Material::Metal: return 0x5a5f66;
    case Material::Door: return 0x4a3322;
    case Material::Awning: return 0x7a2a2a;
    case Material::Roof: return 0x5a3a30;
    default: return 0x808080;
  }
}

std::string fmt(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", static_cast<double>(v));
  return buf;
}

class GrammarLowering {
 public:
  GrammarLowering(const ast::Grammar& g, uint32_t grammar_id, DiagnosticSink& sink,
                  const CompileOptions& options, Library& lib)
      : m_g(g), m_id(grammar_id), m_sink(sink), m_options(options), m_lib(lib) {}

  std::optional<Grammar> run() {
    const uint32_t errors_before = m_sink.errorCount();
    Grammar out;
    out.ir.name = m_g.name;
    out.ir.file = m_sink.file();
    m_ir = &out.ir;
    if (m_g.name.front() == '_' || m_g.name.find("__") != std::string::npos)
      m_sink.error(m_g.loc, "grammar name '" + m_g.name + "' must not start with '_' or contain '__'");
    classes(out);
    declare();
    if (m_g.rules.empty()) {
      m_sink.error(m_g.loc, "grammar '" + m_g.name + "' has no rules");
      return std::nullopt;
    }
    const bool acyclic = checkCycles();
    for (size_t i = 0; i < m_g.rules.size(); ++i) {
      const auto& body = m_g.rules[i].body;
      if (body.kind == ast::Body::Kind::Ref) {
        if (!known(body.ref))
          m_sink.error(body.loc, "undefined rule or terminal '" + body.ref + "'");
        continue;
      }
      m_rule_root[i] = lowerBody(m_g.rules[i].body);
      m_ir->nodes[m_rule_root[i].value].rule = m_g.rules[i].name;
    }
    if (!acyclic || !m_g.broken.empty() || m_sink.errorCount() != errors_before) return std::nullopt;
    for (auto& [node, part, name] : m_patches) m_ir->nodes[node].parts[part].child = resolve(name);
    out.ir.root = resolve(m_g.rules[0].name);
    warnUnused();
    checkDepth(out.ir);
    if (m_sink.errorCount() != errors_before) return std::nullopt;
    return out;
  }

 private:
  void classes(Grammar& out) {
    for (const auto& c : m_g.classes) {
      if (c.name == "default") {
        out.is_default = true;
      } else if (auto bc = buildingClassFromName(c.name)) {
        out.classes.push_back(*bc);
      } else {
        m_sink.error(c.loc, "unknown building class '" + c.name + "'");
      }
    }
  }

  void declare() {
    for (size_t i = 0; i < m_g.rules.size(); ++i) {
      const auto& r = m_g.rules[i];
      if (auto it = m_rules.find(r.name); it != m_rules.end()) {
        const auto& first = m_g.rules[it->second].loc;
        m_sink.error(r.loc, "duplicate rule '" + r.name + "' (first defined at " +
                                std::to_string(first.line) + ":" + std::to_string(first.column) + ")");
        continue;
      }
      m_rules[r.name] = i;
    }
    m_rule_root.assign(m_g.rules.size(), NodeId{});
    for (const auto& t : m_g.terminals) {
      if (m_terminals.count(t.name) || m_rules.count(t.name)) {
        m_sink.error(t.loc, "duplicate name '" + t.name + "' (already a rule or terminal)");
        continue;
      }
      TerminalInfo info;
      info.name = t.name;
      info.grammar = m_id;
      if (!materialFromName(t.material, info.material))
        m_sink.error(t.material_loc, "unknown material '" + t.material +
                                         "' (expected wall, plaster, brick, stone, concrete, glass, "
                                         "frame, wood, metal, door, sign, awning or roof)");
      using C = ast::Terminal::Colour;
      C colour = t.colour;
      if (colour == C::Default)
        colour = info.material == Material::Wall ? C::Wall : info.material == Material::Sign ? C::Shop : C::Constant;
      info.colour_source = colour == C::Wall ? ColourSource::Wall : colour == C::Shop ? ColourSource::Shop : ColourSource::Constant;
      info.colour_linear = srgbToLinear(t.colour == C::Constant ? t.rgb : defaultSrgb(info.material));
      if (colour == C::Wall) info.colour_linear = glm::vec3(1.0f);
      if (colour == C::Shop) info.colour_linear = glm::vec3(1.0f);
      info.depth_m = t.depth_m;
      if (!t.asset.empty()) {
        for (size_t a = 0; a < m_options.assets.size(); ++a)
          if (m_options.assets[a] == t.asset) info.asset = static_cast<uint32_t>(a + 1);
        if (info.asset == 0) m_sink.error(t.asset_loc, "unknown asset '" + t.asset + "'");
      }
      info.flags = (t.lit ? kTerminalFlagLit : 0u) | (t.sign ? kTerminalFlagSign : 0u) |
                   (colour == C::Wall ? kTerminalFlagColourWall : 0u) |
                   (colour == C::Shop ? kTerminalFlagColourShop : 0u);
      Node n;
      n.kind = NodeKind::Terminal;
      n.terminal = TerminalId{static_cast<uint32_t>(m_lib.terminals.size())};
      n.loc = t.loc;
      n.rule = t.name;
      m_lib.terminals.push_back(std::move(info));
      m_terminals[t.name] = addNode(std::move(n));
    }
  }

  NodeId addNode(Node n) {
    m_ir->nodes.push_back(std::move(n));
    return NodeId{static_cast<uint32_t>(m_ir->nodes.size() - 1)};
  }
  ExprId addExpr(ExprNode e) {
    m_ir->exprs.push_back(e);
    return ExprId{static_cast<uint32_t>(m_ir->exprs.size() - 1)};
  }

  // References inside a rule body, in order, for the cycle and usage checks.
  static void refs(const ast::Body& b, std::vector<const ast::Body*>& out) {
    if (b.kind == ast::Body::Kind::Ref) out.push_back(&b);
    for (const auto& p : b.parts) refs(p.body, out);
  }

  bool checkCycles() {
    // 0 unvisited, 1 on the stack, 2 done
    std::vector<int> state(m_g.rules.size(), 0);
    std::vector<size_t> stack;
    bool ok = true;
    std::function<void(size_t)> visit = [&](size_t r) {
      state[r] = 1;
      stack.push_back(r);
      std::vector<const ast::Body*> rs;
      refs(m_g.rules[r].body, rs);
      for (const auto* ref : rs) {
        auto it = m_rules.find(ref->ref);
        if (it == m_rules.end()) continue;
        const size_t s = it->second;
        if (state[s] == 1) {
          std::string path;
          bool on = false;
          for (size_t k : stack) {
            on = on || k == s;
            if (on) path += m_g.rules[k].name + " -> ";
          }
          m_sink.error(ref->loc, "rule '" + m_g.rules[s].name + "' is recursive (" + path + ref->ref +
                                     "); grammars must be finite descents");
          ok = false;
        } else if (state[s] == 0) {
          visit(s);
        }
      }
      stack.pop_back();
      state[r] = 2;
    };
    for (size_t r = 0; r < m_g.rules.size(); ++r)
      if (state[r] == 0 && m_rules[m_g.rules[r].name] == r) visit(r);
    return ok;
  }

  NodeId resolve(const std::string& name) {
    std::string n = name;
    for (size_t hops = 0; hops <= m_g.rules.size(); ++hops) {
      if (auto t = m_terminals.find(n); t != m_terminals.end()) return t->second;
      const size_t r = m_rules.at(n);
      if (m_rule_root[r].valid()) return m_rule_root[r];
      n = m_g.rules[r].body.ref;
    }
    return NodeId{};  // unreachable: cycles were rejected
  }

  NodeId lowerBody(const ast::Body& b) {
    using K = ast::Body::Kind;
    Node n;
    n.loc = b.loc;
    n.axis = b.axis;
    n.per_cell = b.per_cell;
    switch (b.kind) {
      case K::Ref: return NodeId{};  // patched by the caller
      case K::Split: n.kind = NodeKind::Split; break;
      case K::Repeat: n.kind = NodeKind::Repeat; break;
      case K::Entrances: n.kind = NodeKind::Entrances; break;
      case K::If: n.kind = NodeKind::If; break;
      case K::Choose: n.kind = NodeKind::Choose; break;
    }
    if (b.kind == K::Repeat || b.kind == K::Entrances || b.kind == K::If) n.expr = lowerExpr(b.expr);
    if (b.kind == K::Repeat) positive(b.expr, n.expr, "repeat size");
    if (b.kind == K::Entrances) positive(b.expr, n.expr, "door width");
    const NodeId id = addNode(std::move(n));
    std::vector<Part> parts;
    uint32_t repeats = 0, flexible = 0;
    float weight_sum = 0;
    bool weights_const = true;
    for (size_t i = 0; i < b.parts.size(); ++i) {
      const auto& ap = b.parts[i];
      Part p;
      p.kind = ap.kind;
      if (b.kind == K::Split || b.kind == K::Choose) p.size = lowerExpr(ap.size);
      if (b.kind == K::Split) {
        const bool rep = ap.kind == SizeKind::Repeat || ap.kind == SizeKind::RepeatFlexible;
        repeats += rep ? 1 : 0;
        flexible += ap.kind != SizeKind::Absolute ? 1 : 0;
        positive(ap.size, p.size, ap.kind == SizeKind::Relative ? "weight" : "size");
      }
      if (b.kind == K::Choose) {
        auto w = constant(p.size);
        if (w && *w < 0) m_sink.error(ap.size.loc, "choice weight must not be negative (found " + fmt(*w) + ")");
        if (w) weight_sum += std::max(*w, 0.0f); else weights_const = false;
      }
      p.child = lowerChild(ap.body, id, i);
      parts.push_back(p);
    }
    if (b.kind == K::Split && repeats > 1)
      m_sink.error(b.loc, "a split may have at most one repeating part ('*'), found " + std::to_string(repeats));
    if (b.kind == K::Split && flexible == 0)
      m_sink.warning(b.loc, std::string("split(") + (b.axis == Axis::X ? "x" : "y") +
                                ") has no flexible part ('~' or '*'); its sizes are stretched to fill the cell");
    if (b.kind == K::Choose && weights_const && weight_sum <= 0)
      m_sink.error(b.loc, "choice weights sum to zero");
    m_ir->nodes[id.value].parts = std::move(parts);
    return id;
  }

  bool known(const std::string& name) const {
    if (m_rules.count(name) || m_terminals.count(name)) return true;
    // Already reported as a syntax error; the grammar is dropped anyway.
    return std::find(m_g.broken.begin(), m_g.broken.end(), name) != m_g.broken.end();
  }

  NodeId lowerChild(const ast::Body& b, NodeId parent, size_t part) {
    if (b.kind != ast::Body::Kind::Ref) return lowerBody(b);
    if (!known(b.ref)) {
      m_sink.error(b.loc, "undefined rule or terminal '" + b.ref + "'");
      return NodeId{};
    }
    m_used.insert(b.ref);
    m_patches.push_back({parent.value, part, b.ref});
    return NodeId{};
  }

  void positive(const ast::Expr& e, ExprId id, const char* what) {
    if (auto v = constant(id); v && !(*v > 0))
      m_sink.error(e.loc, std::string(what) + " must be positive (found " + fmt(*v) + ")");
  }

  std::optional<float> constant(ExprId id) const {
    if (!id.valid()) return std::nullopt;
    const ExprNode& e = m_ir->expr(id);
    if (e.op == ExprOp::Attr) return std::nullopt;
    if (e.op == ExprOp::Constant) return e.constant;
    auto a = constant(e.a);
    if (!a) return std::nullopt;
    if (e.op == ExprOp::Neg) return -*a;
    if (e.op == ExprOp::Floor) return std::floor(*a);
    if (e.op == ExprOp::Ceil) return std::ceil(*a);
    if (e.op == ExprOp::Abs) return std::fabs(*a);
    if (e.op == ExprOp::Not) return *a == 0 ? 1.0f : 0.0f;
    auto b = constant(e.b);
    if (!b) return std::nullopt;
    switch (e.op) {
      case ExprOp::Add: return *a + *b;
      case ExprOp::Sub: return *a - *b;
      case ExprOp::Mul: return *a * *b;
      case ExprOp::Div: return *a / *b;
      case ExprOp::Min: return std::min(*a, *b);
      case ExprOp::Max: return std::max(*a, *b);
      default: return std::nullopt;  // comparisons are never sizes
    }
  }

  ExprId enumConstant(const ast::Expr& e, Attribute domain) {
    ExprNode c;
    const WallAttributeInfo& info = kWallAttributes[static_cast<uint32_t>(wallAttributeIndex(domain))];
    if (const auto value = info.value_of_name(e.text)) c.constant = static_cast<float>(*value);
    else m_sink.error(e.loc, "unknown " + std::string(info.what) + " '" + e.text + "'");
    return addExpr(c);
  }

  // A wall attribute whose values have names (the table's value-of-name column).
  static std::optional<Attribute> enumDomain(const ast::Expr& e) {
    if (e.kind != ast::Expr::Kind::Name) return std::nullopt;
    auto a = attributeFromName(e.text);
    if (!a) return std::nullopt;
    const int index = wallAttributeIndex(*a);
    if (index >= 0 && kWallAttributes[static_cast<uint32_t>(index)].value_of_name) return a;
    return std::nullopt;
  }

  ExprId lowerExpr(const ast::Expr& e) {
    using K = ast::Expr::Kind;
    ExprNode n;
    switch (e.kind) {
      case K::Number: n.constant = e.value; return addExpr(n);
      case K::Name: {
        auto a = attributeFromName(e.text);
        if (!a) m_sink.error(e.loc, "unknown attribute '" + e.text + "'");
        n.op = ExprOp::Attr;
        n.attr = a.value_or(Attribute::Width);
        return addExpr(n);
      }
      case K::Unary:
        n.op = e.text == "-" ? ExprOp::Neg : ExprOp::Not;
        n.a = lowerExpr(e.args[0]);
        return addExpr(n);
      case K::Call: {
        static const std::map<std::string, std::pair<ExprOp, size_t>> kFns = {
            {"min", {ExprOp::Min, 2}}, {"max", {ExprOp::Max, 2}}, {"floor", {ExprOp::Floor, 1}},
            {"ceil", {ExprOp::Ceil, 1}}, {"abs", {ExprOp::Abs, 1}}};
        auto it = kFns.find(e.text);
        if (it == kFns.end()) {
          m_sink.error(e.loc, "unknown function '" + e.text + "' (expected min, max, floor, ceil or abs)");
          n.op = ExprOp::Attr;  // not a constant: no follow-up "must be positive" error
          return addExpr(n);
        }
        if (e.args.size() != it->second.second) {
          m_sink.error(e.loc, "function '" + e.text + "' takes " + std::to_string(it->second.second) +
                                  " argument(s), found " + std::to_string(e.args.size()));
          n.op = ExprOp::Attr;
          return addExpr(n);
        }
        n.op = it->second.first;
        n.a = lowerExpr(e.args[0]);
        if (e.args.size() > 1) n.b = lowerExpr(e.args[1]);
        return addExpr(n);
      }
      case K::Binary: break;
    }
    static const std::map<std::string, ExprOp> kOps = {
        {"+", ExprOp::Add}, {"-", ExprOp::Sub}, {"*", ExprOp::Mul}, {"/", ExprOp::Div},
        {"%", ExprOp::Mod}, {"<", ExprOp::Lt},  {"<=", ExprOp::Le}, {">", ExprOp::Gt},
        {">=", ExprOp::Ge}, {"==", ExprOp::Eq}, {"!=", ExprOp::Ne}, {"&&", ExprOp::And},
        {"||", ExprOp::Or}};
    n.op = kOps.at(e.text);
    const auto& l = e.args[0];
    const auto& r = e.args[1];
    if (n.op == ExprOp::Eq || n.op == ExprOp::Ne) {
      // `class == retail`: the bare name on the other side is a value of that attribute.
      auto dl = enumDomain(l), dr = enumDomain(r);
      if (dl && r.kind == K::Name && !dr) {
        n.a = lowerExpr(l);
        n.b = enumConstant(r, *dl);
        return addExpr(n);
      }
      if (dr && l.kind == K::Name) {
        n.a = enumConstant(l, *dr);
        n.b = lowerExpr(r);
        return addExpr(n);
      }
    }
    n.a = lowerExpr(l);
    n.b = lowerExpr(r);
    return addExpr(n);
  }

  void warnUnused() {
    // Reachability over names, from the first rule.
    std::set<std::string> seen{m_g.rules[0].name};
    std::vector<std::string> todo{m_g.rules[0].name};
    while (!todo.empty()) {
      const std::string n = todo.back();
      todo.pop_back();
      auto it = m_rules.find(n);
      if (it == m_rules.end()) continue;
      std::vector<const ast::Body*> rs;
      refs(m_g.rules[it->second].body, rs);
      for (const auto* r : rs)
        if (seen.insert(r->ref).second) todo.push_back(r->ref);
    }
    for (size_t i = 0; i < m_g.rules.size(); ++i)
      if (!seen.count(m_g.rules[i].name) && m_rules[m_g.rules[i].name] == i)
        m_sink.warning(m_g.rules[i].loc, "rule '" + m_g.rules[i].name + "' is never used");
    for (const auto& t : m_g.terminals)
      if (!seen.count(t.name) && m_terminals.count(t.name))
        m_sink.warning(t.loc, "terminal '" + t.name + "' is never used");
  }

  void checkDepth(const GrammarIr& ir) {
    std::vector<uint32_t> depth(ir.nodes.size(), 0);
    std::function<uint32_t(NodeId)> deepest = [&](NodeId id) -> uint32_t {
      uint32_t& d = depth[id.value];
      if (d) return d;
      uint32_t m = 0;
      for (const auto& p : ir.node(id).parts) m = std::max(m, deepest(p.child));
      return d = m + 1;
    };
    const uint32_t d = deepest(ir.root);
    if (d > kMaxEvalSteps)
      m_sink.error(m_g.loc, "grammar '" + m_g.name + "' descends up to " + std::to_string(d) +
                                " steps, more than the bound of " + std::to_string(kMaxEvalSteps));
  }

  const ast::Grammar& m_g;
  uint32_t m_id;
  DiagnosticSink& m_sink;
  const CompileOptions& m_options;
  Library& m_lib;
  GrammarIr* m_ir = nullptr;
  std::map<std::string, size_t> m_rules;
  std::map<std::string, NodeId> m_terminals;
  std::vector<NodeId> m_rule_root;
  std::set<std::string> m_used;
  struct Patch {
    uint32_t node;
    size_t part;
    std::string name;
  };
  std::vector<Patch> m_patches;
};

}  // namespace

void lowerFile(const ast::File& file, DiagnosticSink& sink, const CompileOptions& options, Library& library) {
  for (const auto& g : file.grammars) {
    if (library.grammarIdByName(g.name)) {
      sink.error(g.loc, "duplicate grammar '" + g.name + "'");
      continue;
    }
    const size_t terminals_before = library.terminals.size();
    GrammarLowering lowering(g, static_cast<uint32_t>(library.grammars.size()), sink, options, library);
    auto lowered = lowering.run();
    if (!lowered) {
      library.terminals.resize(terminals_before);  // keep ids dense for the grammars that stay
      continue;
    }
    library.grammars.push_back(std::move(*lowered));
  }
}

}  // namespace polis::grammar
