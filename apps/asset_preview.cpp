#include "apps/asset_preview.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <limits>

#include "apps/image_output.hpp"
#include "grammar/terminal_info.hpp"

namespace polis {
namespace {

constexpr uint32_t kColumns = 5;
constexpr float kWallMarginM = 0.35f;  // wall shown around each cell

// sRGB preview colours per grammar::Material, in enum order.
constexpr std::array<glm::vec3, grammar::kMaterialCount> kColours = {{
    {0.82f, 0.70f, 0.52f},  // Wall: an ochre Gruenderzeit plaster
    {0.92f, 0.90f, 0.84f},  // Plaster
    {0.62f, 0.30f, 0.22f},  // Brick
    {0.80f, 0.76f, 0.68f},  // Stone
    {0.66f, 0.66f, 0.64f},  // Concrete
    {0.22f, 0.30f, 0.40f},  // Glass
    {0.96f, 0.96f, 0.94f},  // Frame
    {0.48f, 0.32f, 0.18f},  // Wood
    {0.20f, 0.21f, 0.23f},  // Metal
    {0.36f, 0.22f, 0.13f},  // Door
    {0.12f, 0.36f, 0.62f},  // Sign
    {0.70f, 0.18f, 0.16f},  // Awning
    {0.45f, 0.25f, 0.20f},  // Roof
}};

struct Triangle {
  glm::vec3 p[3];  // metres
  glm::vec3 normal;
  glm::vec3 colour;
};

// The asset in metres plus the wall around its cell (four quads at z = 0).
std::vector<Triangle> sceneOf(const FacadeAsset& asset) {
  const glm::vec2 size = asset.entry.nominal_size_m;
  const glm::vec3 scale(size, 1);
  std::vector<Triangle> out;
  const FacadeAssetMesh& mesh = asset.mesh;
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    Triangle t;
    const FacadeAssetVertex& v0 = mesh.vertices[mesh.indices[i]];
    for (int k = 0; k < 3; ++k) t.p[k] = mesh.vertices[mesh.indices[i + k]].position * scale;
    // Normals follow the contract: the inverse transpose of the cell scale.
    t.normal = glm::normalize(v0.normal / scale);
    t.colour = kColours[std::min<uint32_t>(v0.material, grammar::kMaterialCount - 1)];
    out.push_back(t);
  }
  auto quad = [&](float x0, float y0, float x1, float y1, float z) {
    const glm::vec3 a(x0, y0, z), b(x1, y0, z), c(x1, y1, z), d(x0, y1, z);
    out.push_back({{a, b, c}, {0, 0, 1}, kColours[0]});
    out.push_back({{a, c, d}, {0, 0, 1}, kColours[0]});
  };
  const float m = kWallMarginM;
  quad(-m, -m, size.x + m, 0, 0);
  quad(-m, size.y, size.x + m, size.y + m, 0);
  quad(-m, 0, 0, size.y, 0);
  quad(size.x, 0, size.x + m, size.y, 0);
  // Trim stands on the wall, which the engine still draws inside the cell (hiding the parts
  // anchored in it); openings (glass or a door) replace the wall inside their cell.
  const bool opening =
      std::any_of(mesh.vertices.begin(), mesh.vertices.end(), [](const FacadeAssetVertex& v) {
        return v.material == static_cast<uint32_t>(grammar::Material::Glass) ||
               v.material == static_cast<uint32_t>(grammar::Material::Door);
      });
  if (!opening) quad(0, 0, size.x, size.y, 0);
  return out;
}

void drawTile(const FacadeAsset& asset, uint32_t tile_px, std::vector<uint8_t>& rgba) {
  const std::vector<Triangle> scene = sceneOf(asset);
  // Yaw 35 degrees to see the right-hand reveals, pitch 20 degrees down to see the sills.
  const float yaw = 0.61f, pitch = 0.35f;
  const glm::mat3 ry(glm::vec3(std::cos(yaw), 0, -std::sin(yaw)), glm::vec3(0, 1, 0),
                     glm::vec3(std::sin(yaw), 0, std::cos(yaw)));
  const glm::mat3 rx(glm::vec3(1, 0, 0), glm::vec3(0, std::cos(pitch), std::sin(pitch)),
                     glm::vec3(0, -std::sin(pitch), std::cos(pitch)));
  const glm::mat3 view = rx * ry;
  const glm::vec3 light = glm::normalize(glm::vec3(-0.45f, 0.75f, 0.55f));

  glm::vec2 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  std::vector<std::array<glm::vec3, 3>> projected;
  for (const Triangle& t : scene) {
    std::array<glm::vec3, 3> q;
    for (int k = 0; k < 3; ++k) {
      q[k] = view * t.p[k];
      lo = glm::min(lo, glm::vec2(q[k]));
      hi = glm::max(hi, glm::vec2(q[k]));
    }
    projected.push_back(q);
  }
  const float fit = 0.86f * tile_px / std::max(hi.x - lo.x, hi.y - lo.y);
  const glm::vec2 centre = (lo + hi) / 2.0f;
  std::vector<float> depth(static_cast<std::size_t>(tile_px) * tile_px, -1e9f);
  for (std::size_t ti = 0; ti < scene.size(); ++ti) {
    glm::vec3 s[3];
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 q = projected[ti][k];
      s[k] = {(q.x - centre.x) * fit + tile_px / 2.0f, (centre.y - q.y) * fit + tile_px / 2.0f,
              q.z};
    }
    // Image y points down, so a counter-clockwise (front) triangle has negative area here.
    const float area =
        (s[1].x - s[0].x) * (s[2].y - s[0].y) - (s[1].y - s[0].y) * (s[2].x - s[0].x);
    if (area >= 0) continue;
    const float shade = 0.38f + 0.62f * std::max(0.0f, glm::dot(scene[ti].normal, light));
    const glm::vec3 colour = glm::min(scene[ti].colour * shade, glm::vec3(1));
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({s[0].x, s[1].x, s[2].x}))));
    const int x1 =
        std::min<int>(tile_px - 1, static_cast<int>(std::ceil(std::max({s[0].x, s[1].x, s[2].x}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({s[0].y, s[1].y, s[2].y}))));
    const int y1 =
        std::min<int>(tile_px - 1, static_cast<int>(std::ceil(std::max({s[0].y, s[1].y, s[2].y}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const glm::vec2 p(x + 0.5f, y + 0.5f);
        auto edge = [&](glm::vec3 a, glm::vec3 b) {
          return ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / area;
        };
        const float w0 = edge(s[1], s[2]), w1 = edge(s[2], s[0]), w2 = edge(s[0], s[1]);
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        const float z = w0 * s[0].z + w1 * s[1].z + w2 * s[2].z;
        const std::size_t at = static_cast<std::size_t>(y) * tile_px + x;
        if (z <= depth[at]) continue;
        depth[at] = z;
        for (int c = 0; c < 3; ++c)
          rgba[at * 4 + c] = static_cast<uint8_t>(std::lround(colour[c] * 255));
      }
  }
}

}  // namespace

PreviewImage renderAssetPreview(const FacadeAssetLibrary& library, uint32_t tile_px) {
  PreviewImage image;
  const auto count = static_cast<uint32_t>(library.assets.size());
  const uint32_t rows = (count + kColumns - 1) / kColumns;
  image.width = kColumns * tile_px;
  image.height = std::max(1u, rows) * tile_px;
  image.rgba.assign(static_cast<std::size_t>(image.width) * image.height * 4, 255);
  for (uint32_t i = 0; i < count; ++i) {
    std::vector<uint8_t> tile(static_cast<std::size_t>(tile_px) * tile_px * 4, 255);
    for (std::size_t k = 0; k < tile.size(); k += 4) tile[k] = tile[k + 1] = tile[k + 2] = 236;
    drawTile(library.assets[i], tile_px, tile);
    stampAttribution(tile, tile_px, tile_px, library.assets[i].entry.name);
    const uint32_t ox = (i % kColumns) * tile_px, oy = (i / kColumns) * tile_px;
    for (uint32_t y = 0; y < tile_px; ++y)
      std::copy_n(
          tile.begin() + static_cast<std::ptrdiff_t>(y) * tile_px * 4, tile_px * 4,
          image.rgba.begin() + (static_cast<std::ptrdiff_t>(oy + y) * image.width + ox) * 4);
  }
  return image;
}

}  // namespace polis
