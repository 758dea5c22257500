// Windows, doors and shop windows: recesses into the wall with frames, glass and leaves.
#include "city/facade_asset_shapes.hpp"

namespace polis::asset_shapes {
namespace {

using grammar::Material;

// The cell is the clear opening. Its outer 4 cm are the reveal's lining, a wall-coloured
// frame of solid from the wall plane back to the recess depth whose inner faces are the four
// reveal faces; the rest of the solid lies behind the wall and is never seen.
constexpr float kLiningM = 0.04f;
constexpr float kWindowDepthM = 0.18f;  // a Gruenderzeit brick wall's outer reveal
// Under a sill the lining is lower, so the sill's sloped top stays above it right to the wall.
constexpr float kSillLiningM = 0.02f;
constexpr float kFrameM = 0.06f;    // visible width of the window frame profile
constexpr float kBarM = 0.07f;      // mullion and transom width
constexpr float kOverlapM = 0.01f;  // solids reach into their neighbours by this much
constexpr int kArchSegments = 8;    // chords of a round arch (22.5 degrees each)

// Frame profile z range: against the back of the reveal, 6 cm deep.
constexpr float kFrameBackZ = -0.175f, kFrameFrontZ = -0.115f;
// Bars sit 5 mm behind the frame's face so no two faces are coplanar.
constexpr float kBarBackZ = -0.17f, kBarFrontZ = -0.12f;
constexpr float kGlassBackZ = -0.15f, kGlassFrontZ = -0.14f;

// Height of the transom above the cell bottom: casements below, a fanlight above.
float transomY(float height_m) { return 0.72f * height_m; }

}  // namespace

FacadeAssetMesh window(glm::vec2 size_m) {
  const float w = size_m.x, h = size_m.y, r = kLiningM;
  AssetMeshBuilder b(size_m);
  b.ring(rectLoop(0, 0, w, h), rectLoop(r, kSillLiningM, w - r, h - r), -kWindowDepthM, 0,
         Material::Wall);
  const float fo = r - kOverlapM, fi = r + kFrameM;
  b.ring(rectLoop(fo, fo, w - fo, h - fo), rectLoop(fi, fi, w - fi, h - fi), kFrameBackZ,
         kFrameFrontZ, Material::Frame);
  const float ty = transomY(h), bar_in = fi - kOverlapM;
  b.box({bar_in, ty - kBarM / 2, kBarBackZ}, {w - bar_in, ty + kBarM / 2, kBarFrontZ},
        Material::Frame);
  b.box({w / 2 - kBarM / 2, bar_in, kBarBackZ}, {w / 2 + kBarM / 2, ty, kBarFrontZ},
        Material::Frame);
  const float g = r + kFrameM / 2;
  b.box({g, g, kGlassBackZ}, {w - g, h - g, kGlassFrontZ}, Material::Glass);
  addSill(b, 0, w, 0.05f, -0.12f);
  return b.finish();
}

FacadeAssetMesh windowArched(glm::vec2 size_m) {
  const float w = size_m.x, h = size_m.y, r = kLiningM;
  // A round arch over the full width: springing half the width below the top.
  const float spring = h - w / 2;
  AssetMeshBuilder b(size_m);
  b.ring(archFrameLoop(0, 0, w, spring, h, kArchSegments),
         archLoop(r, kSillLiningM, w - r, spring, h - r, kArchSegments), -kWindowDepthM, 0,
         Material::Wall);
  const float fo = r - kOverlapM, fi = r + kFrameM;
  b.ring(archLoop(fo, fo, w - fo, spring, h - fo, kArchSegments),
         archLoop(fi, fi, w - fi, spring, h - fi, kArchSegments), kFrameBackZ, kFrameFrontZ,
         Material::Frame);
  const float bar_in = fi - kOverlapM;
  b.box({bar_in, spring - kBarM / 2, kBarBackZ}, {w - bar_in, spring + kBarM / 2, kBarFrontZ},
        Material::Frame);
  b.box({w / 2 - kBarM / 2, bar_in, kBarBackZ}, {w / 2 + kBarM / 2, spring, kBarFrontZ},
        Material::Frame);
  const float g = r + kFrameM / 2;
  b.prism(archLoop(g, g, w - g, spring, h - g, kArchSegments), kGlassBackZ, kGlassFrontZ,
          Material::Glass);
  addSill(b, 0, w, 0.05f, -0.12f);
  return b.finish();
}

FacadeAssetMesh door(glm::vec2 size_m) {
  const float w = size_m.x, h = size_m.y, r = 0.05f;
  constexpr float kDepth = 0.25f, kStepM = 0.16f;
  AssetMeshBuilder b(size_m);
  // Reveal lining on three sides; the step closes the bottom.
  b.prism({{0, 0}, {r, 0}, {r, h - r}, {w - r, h - r}, {w - r, 0}, {w, 0}, {w, h}, {0, h}}, -kDepth,
          0, Material::Wall);
  b.sweepX({{-kDepth + 0.01f, 0}, {0.25f, 0}, {0.25f, kStepM}, {-kDepth + 0.01f, kStepM}}, 0, w,
           Material::Stone);
  // Door frame: 7 cm posts and head standing on the step.
  const float fo = r - kOverlapM, fi = r + 0.07f, fy = kStepM - kOverlapM;
  b.prism({{fo, fy},
           {fi, fy},
           {fi, h - fi},
           {w - fi, h - fi},
           {w - fi, fy},
           {w - fo, fy},
           {w - fo, h - fo},
           {fo, h - fo}},
          -0.24f, -0.16f, Material::Frame);
  // The leaf, 4 cm thick, with four raised panels and a lever handle.
  const float lx0 = fi - kOverlapM, lx1 = w - fi + kOverlapM, ly0 = kStepM - 0.005f;
  const float ly1 = h - fi + kOverlapM;
  b.box({lx0, ly0, -0.22f}, {lx1, ly1, -0.18f}, Material::Door);
  const float px0 = lx0 + 0.09f, px1 = lx1 - 0.09f, pm = (px0 + px1) / 2;
  const float rows[2][2] = {{ly0 + 0.15f, ly0 + 0.75f}, {ly0 + 0.97f, ly1 - 0.12f}};
  for (const auto& row : rows) {
    b.box({px0, row[0], -0.185f}, {pm - 0.04f, row[1], -0.168f}, Material::Door);
    b.box({pm + 0.04f, row[0], -0.185f}, {px1, row[1], -0.168f}, Material::Door);
  }
  const float handle_y = ly0 + 0.86f;
  b.box({px1 - 0.12f, handle_y - 0.015f, -0.19f}, {px1 + 0.03f, handle_y + 0.015f, -0.13f},
        Material::Metal);
  return b.finish();
}

FacadeAssetMesh doorMain(glm::vec2 size_m) {
  const float w = size_m.x, h = size_m.y;
  constexpr float kSideM = 0.16f, kHeadM = 0.2f, kDepth = 0.3f, kStepsM = 0.32f;
  AssetMeshBuilder b(size_m);
  // Stone surround: posts and lintel 6 cm proud of the wall, their inner faces the reveal.
  const float s = kSideM, top = h - kHeadM;
  b.prism({{0, 0}, {s, 0}, {s, top}, {w - s, top}, {w - s, 0}, {w, 0}, {w, h}, {0, h}}, -kDepth,
          0.06f, Material::Stone);
  // Keystone in the lintel, proud of the surround.
  b.prism({{w / 2 - 0.07f, top - 0.04f},
           {w / 2 + 0.07f, top - 0.04f},
           {w / 2 + 0.1f, h - 0.03f},
           {w / 2 - 0.1f, h - 0.03f}},
          0.0f, 0.1f, Material::Stone);
  // Two steps up to the door, across the whole cell.
  b.sweepX({{-kDepth + 0.01f, 0},
            {0.4f, 0},
            {0.4f, kStepsM / 2},
            {0.16f, kStepsM / 2},
            {0.16f, kStepsM},
            {-kDepth + 0.01f, kStepsM}},
           0, w, Material::Stone);
  // Frame with a transom; a fanlight of three lights above the double door.
  const float fo = s - kOverlapM, fi = s + 0.07f, fy = kStepsM - kOverlapM;
  const float fz0 = -0.29f, fz1 = -0.21f;
  b.prism({{fo, fy},
           {fi, fy},
           {fi, top - 0.07f},
           {w - fi, top - 0.07f},
           {w - fi, fy},
           {w - fo, fy},
           {w - fo, top + kOverlapM},
           {fo, top + kOverlapM}},
          fz0, fz1, Material::Frame);
  const float fan_y = top - 0.07f - 0.45f;  // fanlight 45 cm tall
  b.box({fi - kOverlapM, fan_y - 0.04f, fz0 + 0.005f},
        {w - fi + kOverlapM, fan_y + 0.04f, fz1 - 0.005f}, Material::Frame);
  b.box({fi - kOverlapM, fan_y, -0.26f}, {w - fi + kOverlapM, top - 0.07f + kOverlapM, -0.25f},
        Material::Glass);
  const float light_w = (w - 2 * fi) / 3;
  for (int i = 1; i <= 2; ++i) {
    const float x = fi + light_w * static_cast<float>(i);
    b.box({x - 0.02f, fan_y, -0.27f}, {x + 0.02f, top - 0.07f + 0.005f, -0.235f}, Material::Frame);
  }
  // Two leaves meeting behind a centre stile, two raised panels each, a knob each.
  const float ly0 = kStepsM - 0.005f, ly1 = fan_y - 0.035f, lz0 = -0.27f, lz1 = -0.22f;
  b.box({fi - kOverlapM, ly0, lz0}, {w / 2 + 0.01f, ly1, lz1}, Material::Door);
  b.box({w / 2 - 0.01f, ly0, lz0}, {w - fi + kOverlapM, ly1, lz1}, Material::Door);
  b.box({w / 2 - 0.025f, ly0 - 0.004f, lz0 - 0.005f}, {w / 2 + 0.025f, ly1 + 0.004f, lz1 + 0.012f},
        Material::Door);
  for (int side = 0; side < 2; ++side) {
    const float x0 = side == 0 ? fi + 0.08f : w / 2 + 0.09f;
    const float x1 = side == 0 ? w / 2 - 0.09f : w - fi - 0.08f;
    b.box({x0, ly0 + 0.15f, lz1 - 0.005f}, {x1, ly0 + 0.75f, lz1 + 0.015f}, Material::Door);
    b.box({x0, ly0 + 0.95f, lz1 - 0.005f}, {x1, ly1 - 0.15f, lz1 + 0.015f}, Material::Door);
    const float kx = side == 0 ? w / 2 - 0.08f : w / 2 + 0.05f;
    b.box({kx, ly0 + 0.82f, lz1 - 0.005f}, {kx + 0.03f, ly0 + 0.88f, lz1 + 0.05f}, Material::Metal);
  }
  return b.finish();
}

FacadeAssetMesh shopWindow(glm::vec2 size_m) {
  const float w = size_m.x, h = size_m.y, r = kLiningM;
  constexpr float kDepth = 0.14f, kProfileM = 0.035f;
  AssetMeshBuilder b(size_m);
  b.ring(rectLoop(0, 0, w, h), rectLoop(r, r, w - r, h - r), -kDepth, 0, Material::Wall);
  // Thin steel frame with a transom under a top light.
  const float fo = r - kOverlapM, fi = r + kProfileM;
  b.ring(rectLoop(fo, fo, w - fo, h - fo), rectLoop(fi, fi, w - fi, h - fi), -0.12f, -0.08f,
         Material::Metal);
  const float ty = h - 0.45f;
  b.box({fi - kOverlapM, ty - 0.015f, -0.115f}, {w - fi + kOverlapM, ty + 0.015f, -0.085f},
        Material::Metal);
  const float g = r + kProfileM / 2;
  b.box({g, g, -0.105f}, {w - g, h - g, -0.095f}, Material::Glass);
  return b.finish();
}

}  // namespace polis::asset_shapes
