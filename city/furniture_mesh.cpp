#include "city/furniture_mesh.hpp"

#include <cmath>
#include <numbers>

namespace polis {
namespace {

constexpr int kPrismSides = 8;  // round enough at street distance, cheap in thousands

// Linear albedos.
const glm::vec3 kSteel(0.18f, 0.19f, 0.20f);
const glm::vec3 kConcrete(0.35f, 0.35f, 0.33f);
const glm::vec3 kBlack(0.02f, 0.02f, 0.02f);
const glm::vec3 kLampLight(0.9f, 0.85f, 0.6f);
const glm::vec3 kWood(0.25f, 0.12f, 0.05f);
const glm::vec3 kPostYellow(0.9f, 0.6f, 0.0f);  // Deutsche Post
const glm::vec3 kMagenta(0.7f, 0.0f, 0.25f);    // Telekom
const glm::vec3 kPhoneGrey(0.45f, 0.45f, 0.45f);
const glm::vec3 kGlass(0.12f, 0.16f, 0.18f);
const glm::vec3 kBinGreen(0.02f, 0.12f, 0.05f);
const glm::vec3 kHydrantRed(0.55f, 0.03f, 0.02f);
const glm::vec3 kSignYellow(0.85f, 0.7f, 0.0f);
const glm::vec3 kSignGreen(0.0f, 0.3f, 0.1f);
const glm::vec3 kRed(0.8f, 0.02f, 0.02f), kAmber(0.9f, 0.45f, 0.0f), kGreen(0.02f, 0.6f, 0.1f);

void addQuad(PropMesh& mesh, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d,
             glm::vec3 normal, glm::vec3 colour) {
  const auto base = static_cast<uint32_t>(mesh.vertices.size());
  for (const glm::vec3& p : {a, b, c, d})
    mesh.vertices.push_back({p, normal, colour, glm::vec2(-1), 0});
  mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

// Axis-aligned box from `lo` to `hi`, flat-shaded.
void addBox(PropMesh& mesh, glm::vec3 lo, glm::vec3 hi, glm::vec3 colour) {
  const glm::vec3 p[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z},
                          {lo.x, hi.y, lo.z}, {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z},
                          {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
  addQuad(mesh, p[0], p[1], p[5], p[4], {0, -1, 0}, colour);
  addQuad(mesh, p[1], p[2], p[6], p[5], {1, 0, 0}, colour);
  addQuad(mesh, p[2], p[3], p[7], p[6], {0, 1, 0}, colour);
  addQuad(mesh, p[3], p[0], p[4], p[7], {-1, 0, 0}, colour);
  addQuad(mesh, p[4], p[5], p[6], p[7], {0, 0, 1}, colour);
  addQuad(mesh, p[3], p[2], p[1], p[0], {0, 0, -1}, colour);
}

// Upright prism about (cx, cy) from z0 to z1 with a closed top; the foot stands in the ground.
void addPrism(PropMesh& mesh, float cx, float cy, float radius, float z0, float z1,
              glm::vec3 colour) {
  const glm::vec3 centre(cx, cy, 0);
  auto rim = [&](int s, float z) {
    const float a = 2 * std::numbers::pi_v<float> * s / kPrismSides;
    return centre + glm::vec3(std::cos(a) * radius, std::sin(a) * radius, z);
  };
  for (int s = 0; s < kPrismSides; ++s) {
    const float mid = 2 * std::numbers::pi_v<float> * (s + 0.5f) / kPrismSides;
    addQuad(mesh, rim(s, z0), rim(s + 1, z0), rim(s + 1, z1), rim(s, z1),
            {std::cos(mid), std::sin(mid), 0}, colour);
  }
  const auto base = static_cast<uint32_t>(mesh.vertices.size());
  for (int s = 0; s < kPrismSides; ++s)
    mesh.vertices.push_back({rim(s, z1), {0, 0, 1}, colour, glm::vec2(-1), 0});
  for (int s = 1; s + 1 < kPrismSides; ++s)
    mesh.indices.insert(mesh.indices.end(), {base, base + s, base + s + 1});
}

void buildLamp(PropMesh& m) {
  addPrism(m, 0, 0, 0.015f, 0, 1.0f, kSteel);
  // The arm reaches out over the street, in front.
  addBox(m, {-0.012f, -0.25f, 0.96f}, {0.012f, 0, 0.985f}, kSteel);
  addBox(m, {-0.04f, -0.32f, 0.94f}, {0.04f, -0.2f, 0.99f}, kSteel);
  addBox(m, {-0.035f, -0.315f, 0.935f}, {0.035f, -0.205f, 0.94f}, kLampLight);
}

void buildSignals(PropMesh& m) {
  addPrism(m, 0, 0, 0.025f, 0, 0.72f, kSteel);
  addBox(m, {-0.05f, -0.04f, 0.62f}, {0.05f, 0.04f, 1.0f}, kBlack);
  const glm::vec3 lights[3] = {kRed, kAmber, kGreen};
  for (int i = 0; i < 3; ++i) {
    const float z = 0.94f - 0.11f * i;
    addBox(m, {-0.03f, -0.045f, z - 0.06f}, {0.03f, -0.04f, z}, lights[i]);
  }
}

void buildBench(PropMesh& m) {
  const float w = 1.0f;  // 0.9 m tall: 1.8 m long
  for (float x : {-w + 0.08f, w - 0.12f}) addBox(m, {x, -0.25f, 0}, {x + 0.04f, 0.2f, 0.48f}, kSteel);
  addBox(m, {-w, -0.28f, 0.44f}, {w, 0.18f, 0.5f}, kWood);
  addBox(m, {-w, 0.18f, 0.58f}, {w, 0.24f, 1.0f}, kWood);
}

void buildPostBox(PropMesh& m) {
  addBox(m, {-0.04f, -0.04f, 0}, {0.04f, 0.04f, 0.4f}, kSteel);
  addBox(m, {-0.22f, -0.15f, 0.38f}, {0.22f, 0.15f, 1.0f}, kPostYellow);
  addBox(m, {-0.12f, -0.155f, 0.86f}, {0.12f, -0.15f, 0.89f}, kBlack);  // the slot
}

void buildTelephone(PropMesh& m) {
  addBox(m, {-0.22f, -0.22f, 0}, {0.22f, 0.22f, 0.86f}, kPhoneGrey);
  addBox(m, {-0.23f, -0.23f, 0.86f}, {0.23f, 0.23f, 1.0f}, kMagenta);
  addBox(m, {-0.17f, -0.225f, 0.1f}, {0.17f, -0.22f, 0.8f}, kGlass);
}

void buildSign(PropMesh& m) {
  addPrism(m, 0, 0, 0.015f, 0, 1.0f, kSteel);
  addBox(m, {-0.09f, -0.03f, 0.78f}, {0.09f, -0.015f, 0.96f}, kSignYellow);
  addBox(m, {-0.05f, -0.033f, 0.82f}, {0.05f, -0.03f, 0.92f}, kSignGreen);
}

void buildShelter(PropMesh& m) {
  // 2.6 m tall: about 3.4 m wide, 1.4 m deep, open towards the road.
  const float w = 0.65f, d = 0.27f;
  for (float x : {-w, w - 0.03f}) addBox(m, {x, d - 0.03f, 0}, {x + 0.03f, d, 0.92f}, kSteel);
  addBox(m, {-w, -d, 0.92f}, {w, d, 1.0f}, kSteel);
  addBox(m, {-w + 0.03f, d - 0.02f, 0.08f}, {w - 0.03f, d - 0.01f, 0.9f}, kGlass);
  addBox(m, {-w, -d + 0.05f, 0.08f}, {-w + 0.01f, d - 0.03f, 0.9f}, kGlass);
  addBox(m, {-w * 0.6f, 0.1f, 0.16f}, {w * 0.6f, d - 0.03f, 0.19f}, kWood);  // the seat
}

}  // namespace

PropMesh buildFurnitureMesh(FurnitureKind kind) {
  PropMesh m;
  switch (kind) {
    case FurnitureKind::StreetLamp: buildLamp(m); break;
    case FurnitureKind::TrafficSignals: buildSignals(m); break;
    case FurnitureKind::Bench: buildBench(m); break;
    case FurnitureKind::PostBox: buildPostBox(m); break;
    case FurnitureKind::Telephone: buildTelephone(m); break;
    case FurnitureKind::WasteBasket:
      addPrism(m, 0, 0, 0.3f, 0, 0.95f, kBinGreen);
      addPrism(m, 0, 0, 0.32f, 0.95f, 1.0f, kSteel);
      break;
    case FurnitureKind::Bollard:
      addPrism(m, 0, 0, 0.1f, 0, 0.92f, kConcrete);
      addPrism(m, 0, 0, 0.11f, 0.92f, 1.0f, kSteel);
      break;
    case FurnitureKind::FireHydrant:
      addPrism(m, 0, 0, 0.16f, 0, 0.82f, kHydrantRed);
      addPrism(m, 0, 0, 0.19f, 0.82f, 1.0f, kHydrantRed);
      addBox(m, {-0.26f, -0.06f, 0.5f}, {0.26f, 0.06f, 0.62f}, kHydrantRed);  // outlets
      break;
    case FurnitureKind::BusStop: buildSign(m); break;
    case FurnitureKind::BusShelter: buildShelter(m); break;
  }
  return m;
}

}  // namespace polis
