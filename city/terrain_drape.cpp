// Ground layers cut along the terrain mesh's lines; sea-level terrain painted as water.
#include "city/terrain_drape.hpp"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <limits>
#include <unordered_map>

namespace polis {
namespace {

// Tolerance in grid units (fractions of the spacing) within which a corner counts as lying
// on a terrain line: no sliver pieces from corners the builder already put on grid lines.
constexpr double kOnLine = 1e-6;
// Pieces smaller than this (m²) are rounding debris of cuts through a corner.
constexpr double kMinPieceArea = 1e-9;
constexpr uint32_t kUnset = std::numeric_limits<uint32_t>::max();

struct Corner {
  glm::dvec2 p;
  double offset;      // height above the terrain surface
  uint32_t original;  // index of the source vertex, kUnset for a cut point
};
using Piece = std::vector<Corner>;

// The three families of terrain lines in grid units: x = k, y = k and x - y = k (cells are
// split south-west to north-east, and all lines lie at multiples of the spacing).
double family(int f, glm::dvec2 g) { return f == 0 ? g.x : f == 1 ? g.y : g.x - g.y; }

// Splits convex `piece` along f = k into the parts below and above.
void splitAt(const Piece& piece, int f, double k, double inv_spacing, Piece& below, Piece& above) {
  below.clear();
  above.clear();
  for (std::size_t i = 0; i < piece.size(); ++i) {
    const Corner& a = piece[i];
    const Corner& b = piece[(i + 1) % piece.size()];
    const double fa = family(f, a.p * inv_spacing) - k, fb = family(f, b.p * inv_spacing) - k;
    if (fa <= kOnLine) below.push_back(a);
    if (fa >= -kOnLine) above.push_back(a);
    if ((fa < -kOnLine && fb > kOnLine) || (fa > kOnLine && fb < -kOnLine)) {
      const double t = fa / (fa - fb);
      const Corner cut{a.p + t * (b.p - a.p), a.offset + t * (b.offset - a.offset), kUnset};
      below.push_back(cut);
      above.push_back(cut);
    }
  }
}

// Cuts `pieces` along every line of family f that crosses them.
void splitFamily(std::vector<Piece>& pieces, int f, double inv_spacing) {
  std::vector<Piece> out;
  Piece below, above;
  for (Piece& piece : pieces) {
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for (const Corner& c : piece) {
      const double v = family(f, c.p * inv_spacing);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    for (double k = std::floor(lo + kOnLine) + 1; k < hi - kOnLine; ++k) {
      splitAt(piece, f, k, inv_spacing, below, above);
      if (below.size() >= 3) out.push_back(below);
      piece.swap(above);
      if (piece.size() < 3) break;
    }
    if (piece.size() >= 3) out.push_back(std::move(piece));
  }
  pieces.swap(out);
}

// The terrain mesh's shading normal anywhere: its vertex normals (central differences over one
// spacing, as Terrain::buildChunks computes them) interpolated over the terrain triangle.
class TerrainNormals {
 public:
  explicit TerrainNormals(const Terrain& terrain)
      : m_terrain(terrain), m_spacing(terrain.spacingM()) {}

  glm::vec3 at(glm::dvec2 p) {
    const glm::dvec2 g = p / m_spacing;
    const int i = static_cast<int>(std::floor(g.x)), j = static_cast<int>(std::floor(g.y));
    const double fu = g.x - i, fv = g.y - j;
    glm::dvec3 n = fu >= fv ? (1 - fu) * node(i, j) + (fu - fv) * node(i + 1, j) +
                                  fv * node(i + 1, j + 1)
                            : (1 - fv) * node(i, j) + (fv - fu) * node(i, j + 1) +
                                  fu * node(i + 1, j + 1);
    return glm::vec3(glm::normalize(n));
  }

 private:
  glm::dvec3 node(int i, int j) {
    const int64_t key = (static_cast<int64_t>(i) << 32) ^ static_cast<uint32_t>(j);
    auto it = m_cache.find(key);
    if (it != m_cache.end()) return it->second;
    auto h = [&](int a, int b) { return m_terrain.surfaceHeightAt(a * m_spacing, b * m_spacing); };
    const double dzdx = (h(i + 1, j) - h(i - 1, j)) / (2 * m_spacing);
    const double dzdy = (h(i, j + 1) - h(i, j - 1)) / (2 * m_spacing);
    const glm::dvec3 n = glm::normalize(glm::dvec3(-dzdx, -dzdy, 1.0));
    m_cache.emplace(key, n);
    return n;
  }

  const Terrain& m_terrain;
  double m_spacing;
  std::unordered_map<int64_t, glm::dvec3> m_cache;
};

double pieceArea(const Corner& a, const Corner& b, const Corner& c) {
  const glm::dvec2 u = b.p - a.p, v = c.p - a.p;
  return 0.5 * (u.x * v.y - u.y * v.x);
}

}  // namespace

void conformGroundToTerrain(GroundMesh& mesh, const Terrain& terrain) {
  if (terrain.isFlat() || mesh.indices.empty()) return;
  const double inv_spacing = 1.0 / terrain.spacingM();
  TerrainNormals normals(terrain);
  auto surface = [&](glm::dvec2 p) { return terrain.surfaceHeightAt(p.x, p.y); };

  std::vector<CityVertex> vertices;
  std::vector<uint32_t> indices;
  vertices.reserve(mesh.vertices.size() * 2);
  indices.reserve(mesh.indices.size() * 2);
  // Source vertices are shared between triangles: copied once as they are (raised triangles)
  // and once re-seated on the terrain (draped triangles).
  std::vector<uint32_t> kept(mesh.vertices.size(), kUnset), draped(mesh.vertices.size(), kUnset);
  auto keep = [&](uint32_t v) {
    if (kept[v] == kUnset) {
      kept[v] = static_cast<uint32_t>(vertices.size());
      vertices.push_back(mesh.vertices[v]);
    }
    return kept[v];
  };
  auto seat = [&](const Corner& c, const CityVertex& like) {
    if (c.original != kUnset && draped[c.original] != kUnset) return draped[c.original];
    CityVertex v = like;
    v.position = glm::vec3(glm::dvec3(c.p, surface(c.p) + c.offset));
    v.normal = normals.at(c.p);
    const auto index = static_cast<uint32_t>(vertices.size());
    vertices.push_back(v);
    if (c.original != kUnset) draped[c.original] = index;
    return index;
  };

  std::vector<Piece> pieces;
  for (GroundDraw& draw : mesh.draws) {
    const auto first = static_cast<uint32_t>(indices.size());
    const uint32_t end = draw.first_index + draw.index_count;
    for (uint32_t t = draw.first_index; t + 2 < end; t += 3) {
      const uint32_t* tri = &mesh.indices[t];
      Piece piece;
      bool on_ground = draw.layer != GroundLayer::Structures;
      for (int k = 0; k < 3 && on_ground; ++k) {
        const glm::vec3& q = mesh.vertices[tri[k]].position;
        const glm::dvec2 p(q.x, q.y);
        const double offset = double(q.z) - surface(p);
        on_ground = std::abs(offset) <= kDrapeMaxOffsetM;
        piece.push_back({p, offset, tri[k]});
      }
      if (!on_ground) {
        for (int k = 0; k < 3; ++k) indices.push_back(keep(tri[k]));
        continue;
      }
      pieces.assign(1, std::move(piece));
      for (int f = 0; f < 3; ++f) splitFamily(pieces, f, inv_spacing);
      const CityVertex& like = mesh.vertices[tri[0]];
      for (const Piece& p : pieces) {
        // Convex and counter-clockwise like its source: a fan keeps both.
        for (std::size_t k = 1; k + 1 < p.size(); ++k) {
          if (pieceArea(p[0], p[k], p[k + 1]) < kMinPieceArea) continue;
          indices.push_back(seat(p[0], like));
          indices.push_back(seat(p[k], like));
          indices.push_back(seat(p[k + 1], like));
        }
      }
    }
    draw.first_index = first;
    draw.index_count = static_cast<uint32_t>(indices.size()) - first;
  }

  mesh.vertices = std::move(vertices);
  mesh.indices = std::move(indices);
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (const CityVertex& v : mesh.vertices) {
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
  }
  if (!mesh.vertices.empty()) {
    mesh.bounds_min = lo;
    mesh.bounds_max = hi;
  }
}

void paintSea(std::vector<TerrainChunk>& chunks, double sea_z, glm::vec3 colour) {
  for (TerrainChunk& chunk : chunks) {
    for (CityVertex& v : chunk.vertices) {
      if (double(v.position.z) > sea_z) continue;
      v.colour = colour;
      v.normal = glm::vec3(0, 0, 1);
    }
  }
}

}  // namespace polis
