// Trim that stands out of the wall: balconies, cornices, sills, sign boards and pilasters.
#include <cmath>
#include <numbers>

#include "city/facade_asset_shapes.hpp"

namespace polis::asset_shapes {
namespace {

using grammar::Material;

// Bars and rails 1.6 cm square, a typical wrought-iron railing.
constexpr float kBarM = 0.016f;

}  // namespace

void addSill(AssetMeshBuilder& builder, float x0, float x1, float height_m, float back_z) {
  constexpr float kNoseZ = 0.06f;
  const float groove_h = 0.25f * height_m;
  builder.sweepX({{back_z, 0},
                  {0.035f, 0},
                  {0.035f, groove_h},
                  {0.045f, groove_h},
                  {0.045f, 0},
                  {kNoseZ, 0},
                  {kNoseZ, 0.6f * height_m},
                  {back_z, height_m}},
                 x0, x1, Material::Stone);
}

FacadeAssetMesh balcony(glm::vec2 size_m) {
  const float w = size_m.x, h = size_m.y;
  constexpr float kDepthM = 0.9f, kSlabM = 0.15f;
  AssetMeshBuilder b(size_m);
  // Stone slab with a chamfered nose, anchored 10 cm into the wall.
  b.sweepX({{-0.1f, 0},
            {kDepthM - 0.04f, 0},
            {kDepthM, 0.04f},
            {kDepthM, kSlabM - 0.03f},
            {kDepthM - 0.03f, kSlabM},
            {-0.1f, kSlabM}},
           0, w, Material::Stone);
  // Railing: corner posts, top and bottom rails on the three open sides, bars between them.
  const float front_z0 = kDepthM - 0.07f, front_z1 = front_z0 + 0.05f;
  const float top_y0 = h - 0.04f, bottom_y0 = kSlabM + 0.02f, bottom_y1 = bottom_y0 + 0.03f;
  for (float px : {0.015f, w - 0.075f})
    b.box({px, kSlabM - 0.03f, front_z0 - 0.005f}, {px + 0.06f, h - 0.005f, front_z1 + 0.005f},
          Material::Metal);
  b.box({0.02f, top_y0, front_z0}, {w - 0.02f, h, front_z1}, Material::Metal);
  b.box({0.02f, bottom_y0, front_z0 + 0.005f}, {w - 0.02f, bottom_y1, front_z1 - 0.005f},
        Material::Metal);
  for (float sx : {0.025f, w - 0.065f}) {
    b.box({sx, top_y0 + 0.002f, -0.02f}, {sx + 0.04f, h - 0.002f, front_z0 + 0.03f},
          Material::Metal);
    b.box({sx, bottom_y0 + 0.002f, -0.02f}, {sx + 0.04f, bottom_y1 - 0.002f, front_z0 + 0.03f},
          Material::Metal);
  }
  const float bar_y0 = bottom_y0 + 0.01f, bar_y1 = top_y0 + 0.02f;
  constexpr int kFrontBars = 6, kSideBars = 4;
  const float front_mid = (front_z0 + front_z1) / 2;
  for (int i = 1; i <= kFrontBars; ++i) {
    const float x = 0.045f + (w - 0.09f) * static_cast<float>(i) / (kFrontBars + 1);
    b.box({x - kBarM / 2, bar_y0, front_mid - kBarM / 2},
          {x + kBarM / 2, bar_y1, front_mid + kBarM / 2}, Material::Metal);
  }
  for (float sx : {0.045f, w - 0.045f})
    for (int i = 1; i <= kSideBars; ++i) {
      const float z = front_z0 * static_cast<float>(i) / (kSideBars + 1);
      b.box({sx - kBarM / 2, bar_y0, z - kBarM / 2}, {sx + kBarM / 2, bar_y1, z + kBarM / 2},
            Material::Metal);
    }
  return b.finish();
}

FacadeAssetMesh cornice(glm::vec2 size_m) {
  const float w = size_m.x;
  // Profile from the bottom: fillet, a small step, a cavetto (hollow) curving out to the
  // corona's soffit, the corona with a drip lip, a top fillet, and a weathered top back to the
  // wall, 0.35 m proud in all. Heights are for a 0.45 m band (anchor "top" keeps them metric).
  AssetOutline p = {{-0.05f, 0}, {0.03f, 0}, {0.03f, 0.04f}, {0.06f, 0.06f}, {0.06f, 0.10f}};
  constexpr int kCoveSegments = 4;
  const float cz = 0.24f, cy = 0.10f, radius = 0.18f;
  for (int k = 1; k < kCoveSegments; ++k) {
    const double t = std::numbers::pi / 2 * k / kCoveSegments;
    p.push_back({static_cast<float>(cz - radius * std::cos(t)),
                 static_cast<float>(cy + radius * std::sin(t))});
  }
  const AssetOutline upper = {{cz, cy + radius}, {0.30f, cy + radius}, {0.30f, 0.265f},
                              {0.31f, 0.265f},   {0.31f, 0.36f},       {0.35f, 0.38f},
                              {0.35f, 0.42f},    {0.31f, 0.45f},       {-0.05f, 0.45f}};
  p.insert(p.end(), upper.begin(), upper.end());
  AssetMeshBuilder b(size_m);
  b.sweepX(p, 0, w, Material::Stone);
  return b.finish();
}

FacadeAssetMesh sill(glm::vec2 size_m) {
  AssetMeshBuilder b(size_m);
  addSill(b, 0, size_m.x, size_m.y, -0.06f);
  return b.finish();
}

FacadeAssetMesh sign(glm::vec2 size_m) {
  const float w = size_m.x, h = size_m.y;
  constexpr float kBorderM = 0.04f;
  AssetMeshBuilder b(size_m);
  // Board face 3 cm proud of the wall (the engine draws the shop icon on its Sign material),
  // framed by a metal border standing 1 cm proud of the board.
  b.box({kBorderM - 0.01f, kBorderM - 0.01f, -0.01f},
        {w - kBorderM + 0.01f, h - kBorderM + 0.01f, 0.03f}, Material::Sign);
  b.ring(rectLoop(0, 0, w, h), rectLoop(kBorderM, kBorderM, w - kBorderM, h - kBorderM), -0.005f,
         0.04f, Material::Metal);
  return b.finish();
}

FacadeAssetMesh pilaster(glm::vec2 size_m) {
  const float w = size_m.x, h = size_m.y;
  AssetMeshBuilder b(size_m);
  // Shaft in the wall's colour, 8 cm proud, between a stone base and capital that span the
  // cell; the shaft reaches into both.
  b.box({0.05f, 0.25f, -0.04f}, {w - 0.05f, h - 0.27f, 0.08f}, Material::Wall);
  b.sweepX({{-0.05f, 0}, {0.13f, 0}, {0.13f, 0.14f}, {0.09f, 0.2f}, {0.09f, 0.3f}, {-0.05f, 0.3f}},
           0, w, Material::Stone);
  b.sweepX({{-0.05f, h - 0.32f},
            {0.09f, h - 0.32f},
            {0.09f, h - 0.22f},
            {0.13f, h - 0.14f},
            {0.16f, h - 0.14f},
            {0.16f, h},
            {-0.05f, h}},
           0, w, Material::Stone);
  return b.finish();
}

}  // namespace polis::asset_shapes
