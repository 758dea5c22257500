// Mirrors the GLSL emitted by glsl_codegen.cpp statement by statement: change both together.
#include "grammar/evaluator.hpp"

#include <algorithm>
#include <cmath>

#include "grammar/pcg_hash.hpp"

namespace polis::grammar {
namespace {

// GLSL min/max/clamp semantics (the operand order matters for NaN only).
float gmin(float a, float b) { return b < a ? b : a; }
float gmax(float a, float b) { return a < b ? b : a; }
float gclamp(float x, float lo, float hi) { return gmin(gmax(x, lo), hi); }
float b2f(bool b) { return b ? 1.0f : 0.0f; }

float floorIndex(const FacadeAttributes& f, float v_centre) {
  const float st = f.height_m / gmax(f.levels, 1.0f);
  const float fl = st > 0.0f ? std::floor(v_centre / st) : 0.0f;
  return gclamp(fl, 0.0f, gmax(std::ceil(f.levels) - 1.0f, 0.0f));
}

bool hasEntrance(const FacadeAttributes& f, float x0, float x1) {
  for (uint32_t i = 0; i < kMaxEntrancesPerFacade; ++i) {
    if (i >= f.entrance_count) break;
    const float u = f.entrance_u[i];
    if (u >= x0 && u < x1) return true;
  }
  return false;
}

float attribute(Attribute a, const FacadeAttributes& f, const EvalCell& c) {
  if (const int wall = wallAttributeIndex(a); wall >= 0)
    return static_cast<float>(wallAttributeValue(f, static_cast<uint32_t>(wall)));
  switch (a) {
    case Attribute::Width: return c.size.x;
    case Attribute::Height: return c.size.y;
    case Attribute::FacadeWidth: return f.width_m;
    case Attribute::FacadeHeight: return f.height_m;
    case Attribute::Storey: return f.height_m / gmax(f.levels, 1.0f);
    case Attribute::Levels: return f.levels;
    case Attribute::Floor: return floorIndex(f, c.min.y + c.size.y * 0.5f);
    case Attribute::Index: return c.index;
    case Attribute::Count: return c.count;
    case Attribute::Entrance: return b2f(hasEntrance(f, c.min.x, c.min.x + c.size.x));
    case Attribute::EntranceMain: return c.entrance_main;
    default: break;
  }
  return 0.0f;
}

float& axisOf(glm::vec2& v, Axis a) { return a == Axis::X ? v.x : v.y; }

struct Walker {
  const GrammarIr& ir;
  const FacadeAttributes& f;
  glm::vec2 p;
  EvalCell cell;

  NodeId split(const Node& n) {
    const float e = axisOf(cell.size, n.axis);
    const float c0 = axisOf(cell.min, n.axis);
    const float pa = axisOf(p, n.axis);
    const size_t np = n.parts.size();
    std::vector<float> s(np);
    int rep = -1;
    for (size_t i = 0; i < np; ++i) {
      const float x = evalExpr(ir, n.parts[i].size, f, cell);
      const bool is_rep = n.parts[i].kind == SizeKind::Repeat || n.parts[i].kind == SizeKind::RepeatFlexible;
      s[i] = is_rep ? gmax(x, 0.01f) : gmax(x, 0.0f);
      if (is_rep && rep < 0) rep = static_cast<int>(i);
    }
    float a = 0.0f, w = 0.0f;
    for (size_t i = 0; i < np; ++i) {
      if (n.parts[i].kind == SizeKind::Absolute) a += s[i];
      if (n.parts[i].kind == SizeKind::Relative) w += s[i];
    }
    float fa = 1.0f;
    if (a > e) fa = e / a;
    const float fr = gmax(e - a, 0.0f);
    float cnt = 0.0f, cp = 0.0f, ru = 0.0f;
    if (rep >= 0) {
      const float r = s[rep];
      const bool flex = n.parts[rep].kind == SizeKind::RepeatFlexible;
      cnt = std::floor(fr / r);
      if (flex || w == 0.0f) cnt = gmax(cnt, 1.0f);
      if (flex || w == 0.0f) {
        const float unit = fr / (cnt * r + w);
        cp = r * unit;
        ru = unit;
      } else {
        cp = r;
        ru = (fr - cnt * r) / w;
      }
    } else {
      ru = w > 0.0f ? fr / w : 0.0f;
      if (w == 0.0f && a > 0.0f) fa = e / a;
    }
    float pos = c0, sp = c0, sz = 0.0f, lp = c0, lz = 0.0f;
    int sel = -1, lst = -1;
    for (size_t i = 0; i < np; ++i) {
      const SizeKind k = n.parts[i].kind;
      const float z = k == SizeKind::Absolute ? s[i] * fa : k == SizeKind::Relative ? s[i] * ru : cnt * cp;
      if (sel < 0 && z > 0.0f) {
        if (pa < pos + z) { sel = static_cast<int>(i); sp = pos; sz = z; }
        else { lst = static_cast<int>(i); lp = pos; lz = z; }
      }
      pos += z;
    }
    if (sel < 0) {
      if (lst >= 0) { sel = lst; sp = lp; sz = lz; }
      else { sel = 0; sp = c0; sz = 0.0f; }
    }
    const uint32_t slot = static_cast<uint32_t>(sel) << 16u;
    if (sel == rep) {
      const float k = cp > 0.0f ? gclamp(std::floor((pa - sp) / cp), 0.0f, gmax(cnt - 1.0f, 0.0f)) : 0.0f;
      axisOf(cell.min, n.axis) = sp + k * cp;
      axisOf(cell.size, n.axis) = cp;
      cell.index = k;
      cell.count = cnt;
      cell.key = childCellKey(cell.key, slot | std::min(static_cast<uint32_t>(k), 65535u));
    } else {
      axisOf(cell.min, n.axis) = sp;
      axisOf(cell.size, n.axis) = sz;
      cell.index = static_cast<float>(sel);
      cell.count = static_cast<float>(np);
      cell.key = childCellKey(cell.key, slot);
    }
    return n.parts[static_cast<size_t>(sel)].child;
  }

  NodeId repeat(const Node& n) {
    const float e = axisOf(cell.size, n.axis);
    const float c0 = axisOf(cell.min, n.axis);
    const float pa = axisOf(p, n.axis);
    const float s = gmax(evalExpr(ir, n.expr, f, cell), 0.01f);
    const float cnt = gmax(1.0f, std::floor(e / s + 0.5f));
    const float cs = e / cnt;
    const float k = cs > 0.0f ? gclamp(std::floor((pa - c0) / cs), 0.0f, cnt - 1.0f) : 0.0f;
    axisOf(cell.min, n.axis) = c0 + k * cs;
    axisOf(cell.size, n.axis) = cs;
    cell.index = k;
    cell.count = cnt;
    cell.key = childCellKey(cell.key, std::min(static_cast<uint32_t>(k), 65535u));
    return n.parts[0].child;
  }

  NodeId entrances(const Node& n) {
    const float x0 = cell.min.x;
    const float x1 = cell.min.x + cell.size.x;
    const float w = gmax(evalExpr(ir, n.expr, f, cell), 0.01f);
    float ds[kMaxEntrancesPerFacade], de[kMaxEntrancesPerFacade], dm[kMaxEntrancesPerFacade];
    int nd = 0;
    for (uint32_t i = 0; i < kMaxEntrancesPerFacade; ++i) {
      if (i >= f.entrance_count) break;
      const float u = f.entrance_u[i];
      if (!(u >= x0 && u < x1)) continue;
      float a = u - w * 0.5f;
      float b = u + w * 0.5f;
      if (a < x0) { a = x0; b = x0 + w; }
      if (b > x1) { b = x1; a = gmax(x1 - w, x0); }
      const float m = ((f.entrance_main_mask >> i) & 1u) != 0u ? 1.0f : 0.0f;
      if (nd > 0 && a < de[nd - 1]) {
        de[nd - 1] = gmax(de[nd - 1], b);
        dm[nd - 1] = gmax(dm[nd - 1], m);
      } else {
        ds[nd] = a; de[nd] = b; dm[nd] = m;
        ++nd;
      }
    }
    const float px = p.x;
    float pos = x0;
    for (int j = 0; j < nd; ++j) {
      if (px < ds[j]) return enterRest(n, j, nd, pos, ds[j] - pos);
      if (px < de[j]) {
        cell.min.x = ds[j];
        cell.size.x = de[j] - ds[j];
        cell.index = static_cast<float>(j);
        cell.count = static_cast<float>(nd);
        cell.entrance_main = dm[j];
        cell.key = childCellKey(cell.key, 2u * static_cast<uint32_t>(j) + 1u);
        return n.parts[0].child;
      }
      pos = de[j];
    }
    return enterRest(n, nd, nd, pos, x1 - pos);
  }
  NodeId enterRest(const Node& n, int j, int nd, float x, float width) {
    cell.min.x = x;
    cell.size.x = width;
    cell.index = static_cast<float>(j);
    cell.count = static_cast<float>(nd + 1);
    cell.entrance_main = 0.0f;
    cell.key = childCellKey(cell.key, 2u * static_cast<uint32_t>(j));
    return n.parts[1].child;
  }

  NodeId choose(const Node& n, NodeId self) {
    std::vector<float> w(n.parts.size());
    float total = 0.0f;
    for (size_t i = 0; i < n.parts.size(); ++i) {
      w[i] = gmax(evalExpr(ir, n.parts[i].size, f, cell), 0.0f);
      total += w[i];
    }
    const uint32_t h = chooseHash(f.seed, self.value, n.per_cell ? cell.key : 0u);
    const float t = chooseUnit(h) * total;
    float acc = 0.0f;
    for (size_t i = 0; i < n.parts.size(); ++i) {
      acc += w[i];
      if (t < acc) return n.parts[i].child;
    }
    return n.parts.back().child;
  }
};

}  // namespace

float evalExpr(const GrammarIr& ir, ExprId id, const FacadeAttributes& f, const EvalCell& c) {
  const ExprNode& e = ir.expr(id);
  auto A = [&] { return evalExpr(ir, e.a, f, c); };
  auto B = [&] { return evalExpr(ir, e.b, f, c); };
  switch (e.op) {
    case ExprOp::Constant: return e.constant;
    case ExprOp::Attr: return attribute(e.attr, f, c);
    case ExprOp::Neg: return -A();
    case ExprOp::Not: return b2f(A() == 0.0f);
    case ExprOp::Add: return A() + B();
    case ExprOp::Sub: return A() - B();
    case ExprOp::Mul: return A() * B();
    case ExprOp::Div: return A() / B();
    case ExprOp::Mod: {
      const float a = A(), b = B();
      return a - b * std::floor(a / b);
    }
    case ExprOp::Lt: return b2f(A() < B());
    case ExprOp::Le: return b2f(A() <= B());
    case ExprOp::Gt: return b2f(A() > B());
    case ExprOp::Ge: return b2f(A() >= B());
    case ExprOp::Eq: return b2f(A() == B());
    case ExprOp::Ne: return b2f(A() != B());
    case ExprOp::And: return b2f(A() != 0.0f && B() != 0.0f);
    case ExprOp::Or: return b2f(A() != 0.0f || B() != 0.0f);
    case ExprOp::Min: return gmin(A(), B());
    case ExprOp::Max: return gmax(A(), B());
    case ExprOp::Floor: return std::floor(A());
    case ExprOp::Ceil: return std::ceil(A());
    case ExprOp::Abs: return std::fabs(A());
  }
  return 0.0f;
}

EvalResult evaluate(const Library& lib, uint32_t grammar_id, const FacadeAttributes& f, float u, float v) {
  EvalResult r;
  if (grammar_id >= lib.grammars.size()) return r;
  const GrammarIr& ir = lib.grammars[grammar_id].ir;
  const glm::vec2 size(f.width_m, f.height_m);
  Walker w{ir, f, glm::vec2(gmin(gmax(u, 0.0f), size.x), gmin(gmax(v, 0.0f), size.y)), {}};
  w.cell.size = size;
  w.cell.key = kRootCellKey;
  NodeId id = ir.root;
  uint32_t step = 0;
  for (; step < kMaxEvalSteps; ++step) {
    const Node& n = ir.node(id);
    if (n.kind == NodeKind::Terminal) {
      r.terminal = n.terminal.value;
      r.depth_m = lib.terminals[n.terminal.value].depth_m;
      break;
    }
    switch (n.kind) {
      case NodeKind::Split: id = w.split(n); break;
      case NodeKind::Repeat: id = w.repeat(n); break;
      case NodeKind::Entrances: id = w.entrances(n); break;
      case NodeKind::If: id = n.parts[evalExpr(ir, n.expr, f, w.cell) != 0.0f ? 0 : 1].child; break;
      case NodeKind::Choose: id = w.choose(n, id); break;
      case NodeKind::Terminal: break;
    }
  }
  r.step_bound_hit = step == kMaxEvalSteps;
  r.steps = r.step_bound_hit ? kMaxEvalSteps : step + 1;
  r.cell_min = w.cell.min;
  r.cell_size = w.cell.size;
  r.cell_key = w.cell.key;
  for (int a = 0; a < 2; ++a)
    r.local[a] = w.cell.size[a] > 0.0f ? gclamp((w.p[a] - w.cell.min[a]) / w.cell.size[a], 0.0f, 1.0f) : 0.5f;
  return r;
}

}  // namespace polis::grammar
