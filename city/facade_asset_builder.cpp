#include "city/facade_asset_builder.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <numeric>

namespace polis {
namespace {

// Positions and normals are snapped to a 2^-16 grid (15 micrometres in a one-metre cell), so
// the generated files do not depend on the last bit of libm or of the optimiser, and corners
// that should meet meet exactly.
float snap(float v) { return std::round(v * 65536.0f) / 65536.0f; }

float cross2(glm::vec2 a, glm::vec2 b, glm::vec2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

float signedArea(const AssetOutline& polygon) {
  float twice = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::vec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return twice / 2;
}

bool insideTriangle(glm::vec2 p, glm::vec2 a, glm::vec2 b, glm::vec2 c) {
  return cross2(a, b, p) >= 0 && cross2(b, c, p) >= 0 && cross2(c, a, p) >= 0;
}

}  // namespace

std::vector<uint32_t> triangulateOutline(const AssetOutline& polygon) {
  std::vector<uint32_t> left(polygon.size());
  std::iota(left.begin(), left.end(), 0u);
  std::vector<uint32_t> out;
  while (left.size() > 3) {
    const std::size_t m = left.size();
    bool clipped = false;
    for (std::size_t k = 0; k < m && !clipped; ++k) {
      const uint32_t i0 = left[(k + m - 1) % m], i1 = left[k], i2 = left[(k + 1) % m];
      const glm::vec2 a = polygon[i0], b = polygon[i1], c = polygon[i2];
      if (cross2(a, b, c) <= 1e-9f) continue;  // reflex (or flat) corner: not an ear
      bool blocked = false;
      for (uint32_t j : left)
        if (j != i0 && j != i1 && j != i2 && insideTriangle(polygon[j], a, b, c)) blocked = true;
      if (blocked) continue;
      out.insert(out.end(), {i0, i1, i2});
      left.erase(left.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
    }
    // Only a self-intersecting outline has no ear; the shapes are ours, so stop rather than loop.
    if (!clipped) return out;
  }
  if (left.size() == 3) out.insert(out.end(), {left[0], left[1], left[2]});
  return out;
}

AssetOutline rectLoop(float x0, float y0, float x1, float y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

AssetOutline archLoop(float x0, float y0, float x1, float spring_y, float top_y, int segments) {
  AssetOutline loop = {{x0, y0}, {x1, y0}};
  const double cx = (x0 + x1) / 2.0, rx = (x1 - x0) / 2.0, ry = top_y - spring_y;
  for (int k = 0; k <= segments; ++k) {
    const double t = std::numbers::pi * k / segments;
    loop.push_back({static_cast<float>(cx + rx * std::cos(t)),
                    static_cast<float>(spring_y + ry * std::sin(t))});
  }
  return loop;
}

AssetOutline archFrameLoop(float x0, float y0, float x1, float spring_y, float y1, int segments) {
  AssetOutline loop = {{x0, y0}, {x1, y0}};
  const int q = segments / 4;
  for (int k = 0; k <= segments; ++k) {
    if (k <= q) {
      loop.push_back({x1, spring_y + (y1 - spring_y) * static_cast<float>(k) / q});
    } else if (k <= 3 * q) {
      loop.push_back({x1 - (x1 - x0) * static_cast<float>(k - q) / (2 * q), y1});
    } else {
      loop.push_back({x0, y1 - (y1 - spring_y) * static_cast<float>(k - 3 * q) / q});
    }
  }
  return loop;
}

AssetMeshBuilder::AssetMeshBuilder(glm::vec2 nominal_size_m) : m_size_m(nominal_size_m) {}

void AssetMeshBuilder::face(const std::vector<glm::vec3>& corners,
                            const std::vector<uint32_t>& triangles, grammar::Material material) {
  std::vector<glm::vec3> p(corners.size());
  for (std::size_t i = 0; i < corners.size(); ++i)
    p[i] = {snap(corners[i].x / m_size_m.x), snap(corners[i].y / m_size_m.y), snap(corners[i].z)};
  // Newell's normal of the whole face: a triangle wound against it shows up as inverted in
  // the mesh checks instead of silently getting its own normal.
  glm::vec3 n(0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const glm::vec3 a = p[i], b = p[(i + 1) % p.size()];
    n += glm::vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  n = glm::length(n) > 0 ? glm::normalize(n) : glm::vec3(0, 0, 1);
  n = {snap(n.x), snap(n.y), snap(n.z)};
  const auto base = static_cast<uint32_t>(m_mesh.vertices.size());
  for (const glm::vec3& q : p) m_mesh.vertices.push_back({q, n, static_cast<uint32_t>(material)});
  for (uint32_t t : triangles) m_mesh.indices.push_back(base + t);
}

void AssetMeshBuilder::extrude(AssetOutline outline, glm::vec3 axis_u, glm::vec3 axis_v, float t0,
                               float t1, grammar::Material material) {
  if (signedArea(outline) < 0) std::reverse(outline.begin(), outline.end());
  const glm::vec3 axis_w = glm::cross(axis_u, axis_v);
  auto at = [&](glm::vec2 p, float t) { return axis_u * p.x + axis_v * p.y + axis_w * t; };
  const auto n = static_cast<uint32_t>(outline.size());
  const std::vector<uint32_t> cap = triangulateOutline(outline);

  std::vector<glm::vec3> top(n), bottom(n);
  for (uint32_t i = 0; i < n; ++i) {
    top[i] = at(outline[i], t1);
    bottom[i] = at(outline[n - 1 - i], t0);  // reversed: seen from -axis_w it is CCW
  }
  std::vector<uint32_t> bottom_cap(cap.size());
  for (std::size_t i = 0; i < cap.size(); i += 3) {
    bottom_cap[i] = n - 1 - cap[i];
    bottom_cap[i + 1] = n - 1 - cap[i + 2];
    bottom_cap[i + 2] = n - 1 - cap[i + 1];
  }
  face(top, cap, material);
  face(bottom, bottom_cap, material);
  for (uint32_t i = 0; i < n; ++i) {
    const glm::vec2 a = outline[i], b = outline[(i + 1) % n];
    face({at(a, t0), at(b, t0), at(b, t1), at(a, t1)}, {0, 1, 2, 0, 2, 3}, material);
  }
}

void AssetMeshBuilder::box(glm::vec3 lo, glm::vec3 hi, grammar::Material material) {
  prism(rectLoop(lo.x, lo.y, hi.x, hi.y), lo.z, hi.z, material);
}

void AssetMeshBuilder::prism(const AssetOutline& outline, float z0, float z1,
                             grammar::Material material) {
  extrude(outline, {1, 0, 0}, {0, 1, 0}, z0, z1, material);
}

void AssetMeshBuilder::sweepX(const AssetOutline& profile, float x0, float x1,
                              grammar::Material material) {
  // (z, y) x (0, 1, 0) points along -x, so the sweep parameter runs over -x.
  extrude(profile, {0, 0, 1}, {0, 1, 0}, -x1, -x0, material);
}

void AssetMeshBuilder::ring(const AssetOutline& outer, const AssetOutline& inner, float z0,
                            float z1, grammar::Material material) {
  const std::size_t n = std::min(outer.size(), inner.size());
  auto at = [](glm::vec2 p, float z) { return glm::vec3(p, z); };
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const glm::vec2 o0 = outer[i], o1 = outer[j], i0 = inner[i], i1 = inner[j];
    face({at(o0, z1), at(o1, z1), at(i1, z1), at(i0, z1)}, {0, 1, 2, 0, 2, 3}, material);
    face({at(i0, z0), at(i1, z0), at(o1, z0), at(o0, z0)}, {0, 1, 2, 0, 2, 3}, material);
    face({at(o0, z0), at(o1, z0), at(o1, z1), at(o0, z1)}, {0, 1, 2, 0, 2, 3}, material);
    face({at(i1, z0), at(i0, z0), at(i0, z1), at(i1, z1)}, {0, 1, 2, 0, 2, 3}, material);
  }
}

FacadeAssetMesh AssetMeshBuilder::finish() const {
  FacadeAssetMesh mesh = m_mesh;
  if (!mesh.vertices.empty()) {
    mesh.bounds_min = mesh.bounds_max = mesh.vertices.front().position;
    for (const FacadeAssetVertex& v : mesh.vertices) {
      mesh.bounds_min = glm::min(mesh.bounds_min, v.position);
      mesh.bounds_max = glm::max(mesh.bounds_max, v.position);
    }
  }
  return mesh;
}

}  // namespace polis
