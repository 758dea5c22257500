// Emits the descent of evaluator.cpp as GLSL, statement by statement and in the same float
// operation order; change both together.
#include "grammar/glsl_codegen.hpp"

#include <algorithm>
#include <cstdio>

namespace polis::grammar {

std::string glslFloat(float v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

namespace {

// The wall attributes of grammar/wall_attribute_table.hpp: FacadeQuery's fields between the
// seed and the entrances, the accessors of the packed FacadeInstance::ids and one unpacking.
std::string wallAttributeGlsl() {
  std::string fields, accessors, unpack;
  for (const WallAttributeInfo& a : kWallAttributes) {
    const std::string member(a.member);
    const std::string component(1, "xyzw"[a.component]);
    fields += "uint " + member + "; ";
    accessors += "uint fgWall_" + member + "(uvec4 ids) { return (ids." + component + " >> " +
                 std::to_string(a.shift) + "u) & " + std::to_string(a.mask()) + "u; }\n";
    unpack += "  q." + member + " = fgWall_" + member + "(ids);\n";
  }
  return "struct FacadeQuery { vec2 uv; vec2 size; float levels; uint seed; " + fields +
         "uint entrance_count; vec4 entrance_u; uint entrance_main_mask; };\n" + accessors +
         "void fgUnpackWallAttributes(inout FacadeQuery q, uvec4 ids) {\n" + unpack + "}\n";
}

const char* kPrelude = R"(struct FacadeHit { uint terminal; vec2 cell_min; vec2 cell_size; uint cell_key; float depth; vec2 local; };

const uint kTerminalFlagLit = 1u;
const uint kTerminalFlagSign = 2u;
const uint kTerminalFlagColourWall = 4u;
const uint kTerminalFlagColourShop = 8u;
)";

const char* kHelpers = R"(
uint fgPcg(uint v) { uint s = v * 747796405u + 2891336453u; uint w = ((s >> ((s >> 28u) + 4u)) ^ s) * 277803737u; return (w >> 22u) ^ w; }
uint fgChildKey(uint key, uint slot) { return fgPcg(key + 0x9E3779B9u * (slot + 1u)); }
float fgMod(float a, float b) { return a - b * floor(a / b); }
float fgFloor(FacadeQuery q, float vc) {
  float st = q.size.y / max(q.levels, 1.0);
  float fl = st > 0.0 ? floor(vc / st) : 0.0;
  return clamp(fl, 0.0, max(ceil(q.levels) - 1.0, 0.0));
}
float fgHasEntrance(FacadeQuery q, float x0, float x1) {
  for (int i = 0; i < 4; ++i) {
    if (uint(i) >= q.entrance_count) break;
    float u = q.entrance_u[i];
    if (u >= x0 && u < x1) return 1.0;
  }
  return 0.0;
}
bool fgEntrances(FacadeQuery q, float x0, float x1, float w, float px, out float smin, out float ssize, out float sidx, out float scnt, out float smain, out uint slot) {
  float ds[4] = float[4](0.0, 0.0, 0.0, 0.0); float de[4] = ds; float dm[4] = ds; int nd = 0;
  for (int i = 0; i < 4; ++i) {
    if (uint(i) >= q.entrance_count) break;
    float u = q.entrance_u[i];
    if (!(u >= x0 && u < x1)) continue;
    float a = u - w * 0.5; float b = u + w * 0.5;
    if (a < x0) { a = x0; b = x0 + w; }
    if (b > x1) { b = x1; a = max(x1 - w, x0); }
    float m = ((q.entrance_main_mask >> uint(i)) & 1u) != 0u ? 1.0 : 0.0;
    if (nd > 0 && a < de[nd - 1]) { de[nd - 1] = max(de[nd - 1], b); dm[nd - 1] = max(dm[nd - 1], m); }
    else { ds[nd] = a; de[nd] = b; dm[nd] = m; nd++; }
  }
  float pos = x0;
  for (int j = 0; j < 4; ++j) {
    if (j >= nd) break;
    if (px < ds[j]) { smin = pos; ssize = ds[j] - pos; sidx = float(j); scnt = float(nd + 1); smain = 0.0; slot = 2u * uint(j); return false; }
    if (px < de[j]) { smin = ds[j]; ssize = de[j] - ds[j]; sidx = float(j); scnt = float(nd); smain = dm[j]; slot = 2u * uint(j) + 1u; return true; }
    pos = de[j];
  }
  smin = pos; ssize = x1 - pos; sidx = float(nd); scnt = float(nd + 1); smain = 0.0; slot = 2u * uint(nd); return false;
}
FacadeHit fgHit(uint t, vec2 cmin, vec2 csize, uint key, vec2 p) {
  FacadeHit h;
  h.terminal = t; h.cell_min = cmin; h.cell_size = csize; h.cell_key = key; h.depth = kTerminalDepth[t];
  h.local = vec2(csize.x > 0.0 ? clamp((p.x - cmin.x) / csize.x, 0.0, 1.0) : 0.5,
                 csize.y > 0.0 ? clamp((p.y - cmin.y) / csize.y, 0.0, 1.0) : 0.5);
  return h;
}
)";

std::string u(uint32_t v) { return std::to_string(v) + "u"; }

class Emitter {
 public:
  Emitter(const GrammarIr& ir, std::string& out) : m_ir(ir), m_out(out) {}

  // One function per node, each calling its children's: the evaluation is a tree of nested
  // branches that every node runs at most once. CPU devices run every branch of a shader for
  // every lane under a mask, so the loop over a switch of all nodes (the fallback, for a
  // grammar whose expansion would be too large) cost the grammar's whole size per step.
  void function() {
    if (!inlinable()) {
      loopFunction();
      return;
    }
    std::vector<bool> emitted(m_ir.nodes.size(), false);
    nodeFunctions(m_ir.root, emitted);
    m_out += "FacadeHit evalFacade_" + m_ir.name + "(FacadeQuery q) {\n"
             "  return " + nodeName(m_ir.root) +
             "(q, clamp(q.uv, vec2(0.0), q.size), vec2(0.0), q.size, 0.0, 1.0, 0.0, 1u);\n}\n\n";
  }

 private:
  // Nodes a full expansion of the tree may hold before the loop form is used instead.
  static constexpr uint64_t kMaxInlinedNodes = 4096;

  // Acyclic (the compiler's checks guarantee it; this guards the recursion below) and small
  // enough when every shared node is expanded at each of its uses.
  bool inlinable() const {
    std::vector<uint64_t> size(m_ir.nodes.size(), 0);
    std::vector<uint8_t> state(m_ir.nodes.size(), 0);  // 0 new, 1 on the path, 2 done
    bool ok = true;
    const auto expand = [&](const auto& self, NodeId id) -> uint64_t {
      if (!ok) return 0;
      uint8_t& st = state[id.value];
      if (st == 1) {
        ok = false;
        return 0;
      }
      if (st == 2) return size[id.value];
      st = 1;
      uint64_t total = 1;
      for (const auto& part : m_ir.node(id).parts) total += self(self, part.child);
      st = 2;
      size[id.value] = std::min(total, kMaxInlinedNodes + 1);
      return size[id.value];
    };
    return expand(expand, m_ir.root) <= kMaxInlinedNodes && ok;
  }

  std::string nodeName(NodeId id) const { return "fgN_" + m_ir.name + "_" + std::to_string(id.value); }

  // A child is called with the state its parent's body left.
  std::string nodeCall(NodeId id) const { return nodeName(id) + "(q, p, cmin, csize, fIdx, fCnt, emain, key)"; }

  // Children first, so every function is declared before its callers.
  void nodeFunctions(NodeId id, std::vector<bool>& emitted) {
    if (emitted[id.value]) return;
    emitted[id.value] = true;
    const Node& n = m_ir.node(id);
    for (const auto& part : n.parts) nodeFunctions(part.child, emitted);
    m_out += "FacadeHit " + nodeName(id) +
             "(FacadeQuery q, vec2 p, vec2 cmin, vec2 csize, float fIdx, float fCnt, float emain, uint key) {";
    if (!n.rule.empty()) m_out += "  // " + n.rule;
    m_out += "\n";
    if (n.kind != NodeKind::Terminal) line("uint node = 0xFFFFFFFFu;");
    nodeBody(n, id);
    if (n.kind != NodeKind::Terminal) {
      std::vector<uint32_t> children;
      for (const auto& part : n.parts)
        if (std::find(children.begin(), children.end(), part.child.value) == children.end())
          children.push_back(part.child.value);
      for (uint32_t c : children) line("if (node == " + u(c) + ") return " + nodeCall(NodeId{c}) + ";");
      line("return fgHit(0u, cmin, csize, key, p);");
    }
    m_out += "}\n";
  }

  void loopFunction() {
    m_out += "FacadeHit evalFacade_" + m_ir.name + "(FacadeQuery q) {\n"
             "  vec2 p = clamp(q.uv, vec2(0.0), q.size);\n"
             "  vec2 cmin = vec2(0.0); vec2 csize = q.size;\n"
             "  float fIdx = 0.0; float fCnt = 1.0; float emain = 0.0; uint key = 1u;\n"
             "  uint node = " + u(m_ir.root.value) + ";\n"
             "  for (int fStep = 0; fStep < " + std::to_string(kMaxEvalSteps) + "; ++fStep) {\n"
             "    switch (node) {\n";
    for (uint32_t i = 0; i < m_ir.nodes.size(); ++i) node(NodeId{i});
    m_out += "    default: return fgHit(0u, cmin, csize, key, p);\n"
             "    }\n  }\n  return fgHit(0u, cmin, csize, key, p);\n}\n\n";
  }

  std::string expr(ExprId id) const {
    const ExprNode& e = m_ir.expr(id);
    auto A = [&] { return expr(e.a); };
    auto B = [&] { return expr(e.b); };
    auto cmp = [&](const char* op) { return "(" + A() + " " + op + " " + B() + " ? 1.0 : 0.0)"; };
    switch (e.op) {
      case ExprOp::Constant: return glslFloat(e.constant);
      case ExprOp::Attr: return attribute(e.attr);
      case ExprOp::Neg: return "(-" + A() + ")";
      case ExprOp::Not: return "(" + A() + " == 0.0 ? 1.0 : 0.0)";
      case ExprOp::Add: return "(" + A() + " + " + B() + ")";
      case ExprOp::Sub: return "(" + A() + " - " + B() + ")";
      case ExprOp::Mul: return "(" + A() + " * " + B() + ")";
      case ExprOp::Div: return "(" + A() + " / " + B() + ")";
      case ExprOp::Mod: return "fgMod(" + A() + ", " + B() + ")";
      case ExprOp::Lt: return cmp("<");
      case ExprOp::Le: return cmp("<=");
      case ExprOp::Gt: return cmp(">");
      case ExprOp::Ge: return cmp(">=");
      case ExprOp::Eq: return cmp("==");
      case ExprOp::Ne: return cmp("!=");
      case ExprOp::And: return "(" + A() + " != 0.0 && " + B() + " != 0.0 ? 1.0 : 0.0)";
      case ExprOp::Or: return "(" + A() + " != 0.0 || " + B() + " != 0.0 ? 1.0 : 0.0)";
      case ExprOp::Min: return "min(" + A() + ", " + B() + ")";
      case ExprOp::Max: return "max(" + A() + ", " + B() + ")";
      case ExprOp::Floor: return "floor(" + A() + ")";
      case ExprOp::Ceil: return "ceil(" + A() + ")";
      case ExprOp::Abs: return "abs(" + A() + ")";
    }
    return "0.0";
  }

  static std::string attribute(Attribute a) {
    if (const int wall = wallAttributeIndex(a); wall >= 0)
      return "float(q." + std::string(kWallAttributes[static_cast<uint32_t>(wall)].member) + ")";
    switch (a) {
      case Attribute::Width: return "csize.x";
      case Attribute::Height: return "csize.y";
      case Attribute::FacadeWidth: return "q.size.x";
      case Attribute::FacadeHeight: return "q.size.y";
      case Attribute::Storey: return "(q.size.y / max(q.levels, 1.0))";
      case Attribute::Levels: return "q.levels";
      case Attribute::Floor: return "fgFloor(q, cmin.y + csize.y * 0.5)";
      case Attribute::Index: return "fIdx";
      case Attribute::Count: return "fCnt";
      case Attribute::Entrance: return "fgHasEntrance(q, cmin.x, cmin.x + csize.x)";
      case Attribute::EntranceMain: return "emain";
      default: break;
    }
    return "0.0";
  }

  void line(const std::string& s) { m_out += "      " + s + "\n"; }

  void node(NodeId id) {
    const Node& n = m_ir.node(id);
    m_out += "    case " + u(id.value) + ": {";
    if (!n.rule.empty()) m_out += "  // " + n.rule;
    m_out += "\n";
    nodeBody(n, id);
    if (n.kind != NodeKind::Terminal) line("break;");
    m_out += "    }\n";
  }

  // Sets `node` to the child taken (the terminal returns its hit).
  void nodeBody(const Node& n, NodeId id) {
    switch (n.kind) {
      case NodeKind::Terminal: line("return fgHit(" + u(n.terminal.value) + ", cmin, csize, key, p);"); break;
      case NodeKind::If:
        line("node = " + expr(n.expr) + " != 0.0 ? " + u(n.parts[0].child.value) + " : " + u(n.parts[1].child.value) + ";");
        break;
      case NodeKind::Split: split(n); break;
      case NodeKind::Repeat: repeat(n); break;
      case NodeKind::Entrances: entrances(n); break;
      case NodeKind::Choose: choose(n, id); break;
    }
  }

  void split(const Node& n) {
    const std::string c = n.axis == Axis::X ? ".x" : ".y";
    line("float e = csize" + c + "; float c0 = cmin" + c + "; float pa = p" + c + ";");
    int rep = -1;
    bool flex = false;
    std::string sum_a = "float a = 0.0;", sum_w = "float w = 0.0;";
    for (size_t i = 0; i < n.parts.size(); ++i) {
      const SizeKind k = n.parts[i].kind;
      const bool is_rep = k == SizeKind::Repeat || k == SizeKind::RepeatFlexible;
      const std::string s = "s" + std::to_string(i);
      line("float " + s + " = max(" + expr(n.parts[i].size) + ", " + (is_rep ? "0.01" : "0.0") + ");");
      if (is_rep && rep < 0) {
        rep = static_cast<int>(i);
        flex = k == SizeKind::RepeatFlexible;
      }
      if (k == SizeKind::Absolute) sum_a += " a += " + s + ";";
      if (k == SizeKind::Relative) sum_w += " w += " + s + ";";
    }
    line(sum_a);
    line(sum_w);
    line("float fa = 1.0;");
    line("if (a > e) fa = e / a;");
    line("float fr = max(e - a, 0.0);");
    line("float rn = 0.0; float cp = 0.0; float ru = 0.0;");
    if (rep >= 0) {
      const std::string r = "s" + std::to_string(rep);
      line("rn = floor(fr / " + r + ");");
      const std::string stretch = "{ float unit = fr / (rn * " + r + " + w); cp = " + r + " * unit; ru = unit; }";
      if (flex) {
        line("rn = max(rn, 1.0);");
        line(stretch);
      } else {
        line("if (w == 0.0) rn = max(rn, 1.0);");
        line("if (w == 0.0) " + stretch + " else { cp = " + r + "; ru = (fr - rn * " + r + ") / w; }");
      }
    } else {
      line("ru = w > 0.0 ? fr / w : 0.0;");
      line("if (w == 0.0 && a > 0.0) fa = e / a;");
    }
    line("float pos = c0; float sp = c0; float sz = 0.0; float lp = c0; float lz = 0.0; int sel = -1; int lst = -1; float z;");
    for (size_t i = 0; i < n.parts.size(); ++i) {
      const SizeKind k = n.parts[i].kind;
      const std::string s = "s" + std::to_string(i), is = std::to_string(i);
      line(std::string("z = ") + (k == SizeKind::Absolute ? s + " * fa" : k == SizeKind::Relative ? s + " * ru" : "rn * cp") + ";");
      line("if (sel < 0 && z > 0.0) { if (pa < pos + z) { sel = " + is + "; sp = pos; sz = z; } else { lst = " + is +
           "; lp = pos; lz = z; } }");
      line("pos += z;");
    }
    line("if (sel < 0) { if (lst >= 0) { sel = lst; sp = lp; sz = lz; } else { sel = 0; sp = c0; sz = 0.0; } }");
    line("switch (sel) {");
    for (size_t i = 0; i < n.parts.size(); ++i) {
      const std::string slot = u(static_cast<uint32_t>(i) << 16u);
      const std::string child = u(n.parts[i].child.value);
      if (static_cast<int>(i) == rep) {
        line("case " + std::to_string(i) + ": { float k = cp > 0.0 ? clamp(floor((pa - sp) / cp), 0.0, max(rn - 1.0, 0.0)) : 0.0; cmin" + c +
             " = sp + k * cp; csize" + c + " = cp; fIdx = k; fCnt = rn; key = fgChildKey(key, " + slot +
             " | min(uint(k), 65535u)); node = " + child + "; break; }");
      } else {
        line("case " + std::to_string(i) + ": cmin" + c + " = sp; csize" + c + " = sz; fIdx = " + glslFloat(static_cast<float>(i)) +
             "; fCnt = " + glslFloat(static_cast<float>(n.parts.size())) + "; key = fgChildKey(key, " + slot + "); node = " + child +
             "; break;");
      }
    }
    line("}");
  }

  void repeat(const Node& n) {
    const std::string c = n.axis == Axis::X ? ".x" : ".y";
    line("float e = csize" + c + "; float c0 = cmin" + c + "; float pa = p" + c + ";");
    line("float s = max(" + expr(n.expr) + ", 0.01);");
    line("float rn = max(1.0, floor(e / s + 0.5)); float cs = e / rn;");
    line("float k = cs > 0.0 ? clamp(floor((pa - c0) / cs), 0.0, rn - 1.0) : 0.0;");
    line("cmin" + c + " = c0 + k * cs; csize" + c + " = cs; fIdx = k; fCnt = rn; key = fgChildKey(key, min(uint(k), 65535u));");
    line("node = " + u(n.parts[0].child.value) + ";");
  }

  void entrances(const Node& n) {
    line("float smin; float ssize; float sidx; float scnt; float smain; uint slot;");
    line("bool door = fgEntrances(q, cmin.x, cmin.x + csize.x, max(" + expr(n.expr) +
         ", 0.01), p.x, smin, ssize, sidx, scnt, smain, slot);");
    line("cmin.x = smin; csize.x = ssize; fIdx = sidx; fCnt = scnt; emain = smain; key = fgChildKey(key, slot);");
    line("node = door ? " + u(n.parts[0].child.value) + " : " + u(n.parts[1].child.value) + ";");
  }

  void choose(const Node& n, NodeId id) {
    std::string tot = "float tot = 0.0;";
    for (size_t i = 0; i < n.parts.size(); ++i) {
      const std::string w = "w" + std::to_string(i);
      line("float " + w + " = max(" + expr(n.parts[i].size) + ", 0.0);");
      tot += " tot += " + w + ";";
    }
    line(tot);
    line("uint h = fgPcg(q.seed ^ fgPcg(" + u(id.value) + " ^ fgPcg(" + (n.per_cell ? "key" : "0u") + ")));");
    line("float t = float(h >> 8u) * (1.0 / 16777216.0);");
    line("float acc = 0.0; bool done = false; node = " + u(n.parts.back().child.value) + ";");
    for (size_t i = 0; i < n.parts.size(); ++i)
      line("acc += w" + std::to_string(i) + "; if (!done && t < acc) { node = " + u(n.parts[i].child.value) + "; done = true; }");
  }

  const GrammarIr& m_ir;
  std::string& m_out;
};

}  // namespace

std::string generateGlsl(const Library& lib) {
  std::string out = "// Facade grammars, generated by the polis grammar compiler. Do not edit.\n"
                    "#ifndef POLIS_FACADE_GRAMMARS\n#define POLIS_FACADE_GRAMMARS\n\n";
  out += wallAttributeGlsl();
  out += kPrelude;
  const size_t nt = lib.terminals.size();
  const std::string n = std::to_string(nt);
  std::string mat, col, dep, ast, flg, names;
  for (size_t i = 0; i < nt; ++i) {
    const TerminalInfo& t = lib.terminals[i];
    const std::string sep = i + 1 < nt ? ", " : "";
    mat += u(static_cast<uint32_t>(t.material)) + sep;
    col += "vec3(" + glslFloat(t.colour_linear.x) + ", " + glslFloat(t.colour_linear.y) + ", " + glslFloat(t.colour_linear.z) + ")" + sep;
    dep += glslFloat(t.depth_m) + sep;
    ast += u(t.asset) + sep;
    flg += u(t.flags) + sep;
    const std::string grammar = i == 0 ? "" : lib.grammars[t.grammar].ir.name + ".";
    names += "//   " + std::to_string(i) + ": " + grammar + t.name + " (" + std::string(materialName(t.material)) + ")\n";
  }
  out += "\n// Terminals:\n" + names;
  out += "const uint kFacadeTerminalCount = " + u(static_cast<uint32_t>(nt)) + ";\n";
  out += "const uint kTerminalMaterial[" + n + "] = uint[" + n + "](" + mat + ");\n";
  out += "const vec3 kTerminalColour[" + n + "] = vec3[" + n + "](" + col + ");\n";
  out += "const float kTerminalDepth[" + n + "] = float[" + n + "](" + dep + ");\n";
  out += "const uint kTerminalAsset[" + n + "] = uint[" + n + "](" + ast + ");\n";
  out += "const uint kTerminalFlags[" + n + "] = uint[" + n + "](" + flg + ");\n";
  out += "const uint kFacadeGrammarCount = " + u(static_cast<uint32_t>(lib.grammars.size())) + ";\n";
  for (size_t g = 0; g < lib.grammars.size(); ++g)
    out += "const uint kFacadeGrammar_" + lib.grammars[g].ir.name + " = " + u(static_cast<uint32_t>(g)) + ";\n";
  out += kHelpers;
  out += "\n";
  for (const auto& g : lib.grammars) Emitter(g.ir, out).function();
  out += "FacadeHit evalFacade(uint grammar, FacadeQuery q) {\n  switch (grammar) {\n";
  for (size_t g = 0; g < lib.grammars.size(); ++g)
    out += "  case " + u(static_cast<uint32_t>(g)) + ": return evalFacade_" + lib.grammars[g].ir.name + "(q);\n";
  out += "  }\n  FacadeHit h; h.terminal = 0u; h.cell_min = vec2(0.0); h.cell_size = vec2(0.0); h.cell_key = 0u;\n"
         "  h.depth = 0.0; h.local = vec2(0.5); return h;\n}\n\n#endif  // POLIS_FACADE_GRAMMARS\n";
  return out;
}

}  // namespace polis::grammar
