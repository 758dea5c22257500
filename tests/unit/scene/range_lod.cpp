// Distance levels of buildings (engine/range_lod): real roofs from the city builder get fewer
// triangles per level, stay within the error bound seen from above, keep their outline (no
// hole in the top view), their normals and colours; bad ranges are skipped, not fatal.
#include "engine/range_lod.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <optional>
#include <set>
#include <tuple>

#include "city/city_builder.hpp"

namespace polis {
namespace {

struct Built {
  CityMesh mesh;
  std::vector<MeshLodLevel> objects;
  std::vector<RoofShape> shapes;
};

Polygon circle(glm::dvec2 centre, double radius, int n) {
  Polygon p;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    p.outer.push_back(centre + radius * glm::dvec2(std::cos(a), std::sin(a)));
  }
  return p;
}

Polygon rectangle(glm::dvec2 at, double w, double h) {
  return {{at, at + glm::dvec2(w, 0), at + glm::dvec2(w, h), at + glm::dvec2(0, h)}, {}};
}

Polygon lShape(glm::dvec2 at) {
  return {{at, at + glm::dvec2(24, 0), at + glm::dvec2(24, 9), at + glm::dvec2(9, 9),
           at + glm::dvec2(9, 20), at + glm::dvec2(0, 20)},
          {}};
}

// One building per roof shape, on a rectangle, an L and a round tower (curved roofs).
Built buildGallery() {
  Built b;
  Diagnostics diagnostics;
  const RoofShape shapes[] = {RoofShape::Flat,    RoofShape::Gabled,  RoofShape::Hipped,
                              RoofShape::Mansard, RoofShape::Gambrel, RoofShape::Pyramidal,
                              RoofShape::Dome,    RoofShape::Onion,   RoofShape::Cone};
  int slot = 0;
  for (RoofShape shape : shapes) {
    for (int footprint = 0; footprint < 3; ++footprint, ++slot) {
      const glm::dvec2 at(40.0 * (slot % 6), 40.0 * (slot / 6));
      BuildingRecord record;
      record.osm_id = 100 + slot;
      record.polygons = {footprint == 0   ? rectangle(at, 18, 11)
                         : footprint == 1 ? lShape(at)
                                          : circle(at + glm::dvec2(10, 10), 8, 32)};
      BuildingSpec spec;
      spec.base_m = 0;
      spec.wall_top_m = 9;
      spec.roof_top_m = shape == RoofShape::Flat ? 9 : 15;
      spec.roof_shape = shape;
      spec.levels = 3;
      const auto first = static_cast<uint32_t>(b.mesh.indices.size());
      if (!appendBuilding(record, spec, static_cast<uint32_t>(b.objects.size()), b.mesh, "test",
                          diagnostics, nullptr))
        continue;
      b.objects.push_back({first, static_cast<uint32_t>(b.mesh.indices.size()) - first});
      b.shapes.push_back(shape);
    }
  }
  return b;
}

// Highest point of the upward-facing triangles over (x, y): what a view from above sees.
std::optional<float> topHeight(const CityMesh& mesh, std::span<const uint32_t> indices,
                               MeshLodLevel range, glm::vec2 at) {
  std::optional<float> top;
  for (uint32_t t = range.first_index; t + 2 < range.first_index + range.index_count; t += 3) {
    const glm::vec3 a = mesh.vertices[indices[t]].position,
                    b = mesh.vertices[indices[t + 1]].position,
                    c = mesh.vertices[indices[t + 2]].position;
    const float area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (area <= 1e-6f) continue;  // downward or vertical
    const float u = ((b.x - at.x) * (c.y - at.y) - (c.x - at.x) * (b.y - at.y)) / area;
    const float v = ((c.x - at.x) * (a.y - at.y) - (a.x - at.x) * (c.y - at.y)) / area;
    const float w = 1 - u - v;
    if (u < 0 || v < 0 || w < 0) continue;
    const float z = u * a.z + v * b.z + w * c.z;
    top = top ? std::max(*top, z) : z;
  }
  return top;
}

// Distance from p to the nearest triangle of the range (Ericson, Real-Time Collision
// Detection 5.1.5).
glm::vec3 closestOnTriangle(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const float denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

float distanceTo(const CityMesh& mesh, std::span<const uint32_t> indices, MeshLodLevel range,
                 glm::vec3 p) {
  float best = 1e30f;
  for (uint32_t t = range.first_index; t + 2 < range.first_index + range.index_count; t += 3) {
    const glm::vec3 q = closestOnTriangle(p, mesh.vertices[indices[t]].position,
                                          mesh.vertices[indices[t + 1]].position,
                                          mesh.vertices[indices[t + 2]].position);
    best = std::min(best, glm::length(q - p));
  }
  return best;
}

// The open edges of the range's surface, by position (vertices split for their normals
// welded), floors left out: a roof's eaves, where it meets the walls.
std::set<std::array<float, 6>> borderEdges(const CityMesh& mesh, std::span<const uint32_t> indices,
                                           MeshLodLevel range, float floor_z) {
  std::map<std::array<float, 6>, int> count;
  for (uint32_t t = range.first_index; t + 2 < range.first_index + range.index_count; t += 3) {
    const CityVertex* v[3] = {&mesh.vertices[indices[t]], &mesh.vertices[indices[t + 1]],
                              &mesh.vertices[indices[t + 2]]};
    const glm::vec3 n =
        glm::cross(v[1]->position - v[0]->position, v[2]->position - v[0]->position);
    if (n.z < -0.99f * glm::length(n) && v[0]->position.z < floor_z + 0.01f) continue;
    for (int k = 0; k < 3; ++k) {
      glm::vec3 a = v[k]->position, b = v[(k + 1) % 3]->position;
      if (std::tie(b.x, b.y, b.z) < std::tie(a.x, a.y, a.z)) std::swap(a, b);
      ++count[{a.x, a.y, a.z, b.x, b.y, b.z}];
    }
  }
  std::set<std::array<float, 6>> border;
  for (const auto& [edge, n] : count)
    if (n == 1) border.insert(edge);
  return border;
}

TEST(RangeLod, RoofsShrinkWithinTheirErrorAndKeepTheirOutline) {
  const Built b = buildGallery();
  ASSERT_GE(b.objects.size(), 24u);
  const RangeLodOptions options;
  const RangeLods lods = buildRangeLods(b.mesh.vertices, b.mesh.indices, b.objects, 3, options);
  ASSERT_EQ(lods.levels, 3u);
  ASSERT_EQ(lods.ranges.size(), b.objects.size() * 3);
  ASSERT_GE(lods.indices.size(), b.mesh.indices.size());
  std::size_t triangles[3] = {0, 0, 0}, curved[3] = {0, 0, 0};
  for (std::size_t o = 0; o < b.objects.size(); ++o) {
    EXPECT_EQ(lods.at(o, 0).first_index, b.objects[o].first_index);
    EXPECT_EQ(lods.at(o, 0).index_count, b.objects[o].index_count);
    // Level 0 keeps every triangle, in a new order within the building's range.
    std::vector<std::array<uint32_t, 3>> given, reordered;
    for (uint32_t t = 0; t < b.objects[o].index_count; t += 3) {
      const uint32_t i = b.objects[o].first_index + t;
      given.push_back({b.mesh.indices[i], b.mesh.indices[i + 1], b.mesh.indices[i + 2]});
      reordered.push_back({lods.indices[i], lods.indices[i + 1], lods.indices[i + 2]});
    }
    std::sort(given.begin(), given.end());
    std::sort(reordered.begin(), reordered.end());
    EXPECT_EQ(given, reordered) << "object " << o;
    // Every building loses at least its floor at level 1.
    EXPECT_LT(lods.at(o, 1).index_count, lods.at(o, 0).index_count) << "object " << o;
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (uint32_t i = 0; i < b.objects[o].index_count; ++i) {
      lo = glm::min(lo, b.mesh.vertices[b.mesh.indices[b.objects[o].first_index + i]].position);
      hi = glm::max(hi, b.mesh.vertices[b.mesh.indices[b.objects[o].first_index + i]].position);
    }
    const glm::vec3 size = hi - lo;
    const float extent = std::max({size.x, size.y, size.z});
    for (uint32_t l = 0; l < 3; ++l) {
      const MeshLodLevel r = lods.at(o, l);
      ASSERT_EQ(r.index_count % 3, 0u);
      ASSERT_LE(r.first_index + r.index_count, lods.indices.size());
      if (l > 0) {
        EXPECT_LE(r.index_count, lods.at(o, l - 1).index_count);
      }
      triangles[l] += r.index_count / 3;
      const RoofShape shape = b.shapes[o];
      if (shape == RoofShape::Dome || shape == RoofShape::Onion || shape == RoofShape::Cone)
        curved[l] += r.index_count / 3;
      for (uint32_t t = r.first_index; t + 2 < r.first_index + r.index_count; t += 3) {
        const CityVertex* v[3] = {&b.mesh.vertices[lods.indices[t]],
                                  &b.mesh.vertices[lods.indices[t + 1]],
                                  &b.mesh.vertices[lods.indices[t + 2]]};
        const glm::vec3 n =
            glm::cross(v[1]->position - v[0]->position, v[2]->position - v[0]->position);
        if (glm::length(n) < 1e-4f) continue;
        // Corners keep a normal of their own surface (a roof is not shaded like the floor);
        // on a dome's steep rim a coarse triangle leans far from its smooth vertex normals.
        for (const CityVertex* corner : v)
          EXPECT_GT(glm::dot(corner->normal, glm::normalize(n)), 0.0f)
              << "object " << o << " level " << l;
      }
      if (l == 0) continue;
      // The outline exactly: the eaves keep every vertex where the walls meet them.
      EXPECT_EQ(borderEdges(b.mesh, lods.indices, r, lo.z),
                borderEdges(b.mesh, lods.indices, lods.at(o, 0), lo.z))
          << "object " << o << " level " << l;
      const float bound =
          std::min(options.max_error_share[l - 1] * extent, options.max_error_m[l - 1]);
      // Both surfaces (floors aside) within twice the bound of each other: meshoptimizer's
      // error estimate is not a strict bound.
      const float tolerance = 2 * bound + 0.01f;
      const MeshLodLevel full = lods.at(o, 0);
      for (uint32_t i = full.first_index; i < full.first_index + full.index_count; ++i) {
        const CityVertex& v = b.mesh.vertices[lods.indices[i]];
        if (v.normal.z < -0.99f && v.position.z < lo.z + 0.01f) continue;  // the floor
        EXPECT_LT(distanceTo(b.mesh, lods.indices, r, v.position), tolerance)
            << "object " << o << " level " << l;
      }
      for (uint32_t t = r.first_index; t + 2 < r.first_index + r.index_count; t += 3) {
        glm::vec3 centre(0);
        for (int k = 0; k < 3; ++k) centre += b.mesh.vertices[lods.indices[t + k]].position / 3.0f;
        EXPECT_LT(distanceTo(b.mesh, lods.indices, full, centre), tolerance)
            << "object " << o << " level " << l;
      }
      // From above, no hole: every point well inside what the full roof covers is covered
      // (its silhouette, a dome's bulge beyond the walls, may move by the error bound).
      int samples = 0;
      for (float x = lo.x + 0.37f; x < hi.x; x += 0.5f)
        for (float y = lo.y + 0.29f; y < hi.y; y += 0.5f) {
          bool inside = true;
          for (glm::vec2 d : {glm::vec2(0), glm::vec2(tolerance, 0), glm::vec2(-tolerance, 0),
                              glm::vec2(0, tolerance), glm::vec2(0, -tolerance)})
            inside = inside && topHeight(b.mesh, lods.indices, full, glm::vec2(x, y) + d);
          if (!inside) continue;
          ++samples;
          EXPECT_TRUE(topHeight(b.mesh, lods.indices, r, {x, y}))
              << "hole at " << x << ", " << y << " in object " << o << " level " << l;
        }
      EXPECT_GT(samples, 100) << "object " << o;
    }
  }
  // A building whose roof did not simplify costs no indices: level 1 is a prefix of level 0.
  const MeshLodLevel flat0 = lods.at(0, 0), flat1 = lods.at(0, 1);
  EXPECT_EQ(flat1.first_index, flat0.first_index) << "flat roof";
  EXPECT_EQ(lods.at(0, 2).first_index, flat0.first_index);
  // Floors are half the triangles of a flat building; curved roofs simplify further.
  EXPECT_LT(triangles[1], triangles[0] * 0.7);
  EXPECT_LT(triangles[2], triangles[1]);
  EXPECT_LT(curved[2], curved[0] * 0.35);
  std::printf("triangles per level: %zu %zu %zu (curved roofs %zu %zu %zu)\n", triangles[0],
              triangles[1], triangles[2], curved[0], curved[1], curved[2]);
}

TEST(RangeLod, LevelsOneAndBadRangesAreSafe) {
  const Built b = buildGallery();
  const RangeLods one = buildRangeLods(b.mesh.vertices, b.mesh.indices, b.objects, 1);
  EXPECT_EQ(one.levels, 1u);
  EXPECT_EQ(one.indices, b.mesh.indices) << "one level: nothing reordered";
  ASSERT_EQ(one.ranges.size(), b.objects.size());
  // Indices naming no vertex are left out of the simplified levels; an empty range stays empty.
  std::vector<uint32_t> indices = b.mesh.indices;
  indices[b.objects[2].first_index + 4] = 1u << 30;
  std::vector<MeshLodLevel> objects = b.objects;
  objects.push_back({static_cast<uint32_t>(indices.size()), 0});
  const RangeLods lods = buildRangeLods(b.mesh.vertices, indices, objects, 3);
  for (uint32_t l = 1; l < 3; ++l) {
    const MeshLodLevel r = lods.at(2, l);
    for (uint32_t i = r.first_index; i < r.first_index + r.index_count; ++i)
      EXPECT_LT(lods.indices[i], b.mesh.vertices.size());
    EXPECT_EQ(lods.at(objects.size() - 1, l).index_count, 0u);
  }
}

}  // namespace
}  // namespace polis
