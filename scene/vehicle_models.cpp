#include "scene/vehicle_models.hpp"

#include <glm/geometric.hpp>

namespace polis {
namespace {

// Linear albedo of common car paints (sRGB picks, linearised by eye).
constexpr std::array<glm::vec3, kCarColours> kPaints{{{0.80f, 0.80f, 0.78f},
                                                      {0.02f, 0.02f, 0.025f},
                                                      {0.45f, 0.46f, 0.48f},
                                                      {0.02f, 0.04f, 0.12f},
                                                      {0.45f, 0.03f, 0.03f},
                                                      {0.15f, 0.15f, 0.16f}}};
constexpr glm::vec3 kGlass{0.03f, 0.04f, 0.05f};
constexpr glm::vec3 kTyre{0.02f, 0.02f, 0.02f};

// An axis-aligned box in metres, outward normals, counter-clockwise from outside.
void addBox(VehicleModel& m, glm::vec3 lo, glm::vec3 hi, glm::vec3 albedo) {
  const glm::vec3 size = hi - lo;
  auto face = [&](glm::vec3 origin, glm::vec3 u, glm::vec3 v) {
    const glm::vec3 normal = glm::normalize(glm::cross(u, v));
    const auto base = static_cast<uint32_t>(m.vertices.size());
    for (glm::vec3 p : {origin, origin + u, origin + u + v, origin + v})
      m.vertices.push_back({p, normal, albedo, {-1.0f, -1.0f}, kNoObject});
    for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
  };
  const glm::vec3 x(size.x, 0, 0), y(0, size.y, 0), z(0, 0, size.z);
  face(lo, y, x);               // bottom
  face(lo + z, x, y);           // top
  face(lo, x, z);               // -y side
  face(lo + y, z, x);           // +y side
  face(lo, z, y);               // -x (back)
  face(lo + x, y, z);           // +x (front)
}

void normalise(VehicleModel& m) {
  for (MeshVertex& v : m.vertices) v.position /= float(m.height_m);
}

}  // namespace

VehicleModel carModel(int colour) {
  VehicleModel m;
  m.height_m = 1.5;
  const glm::vec3 paint = kPaints[std::size_t(colour) % kPaints.size()];
  // 4.4 m long, 1.8 m wide, centred on the origin; wheels 0.65 m across.
  for (float x : {-1.35f, 1.35f})
    for (float y : {-0.78f, 0.62f}) addBox(m, {x - 0.32f, y, 0.0f}, {x + 0.32f, y + 0.16f, 0.64f}, kTyre);
  addBox(m, {-2.2f, -0.9f, 0.28f}, {2.2f, 0.9f, 0.95f}, paint);    // body
  addBox(m, {-1.3f, -0.8f, 0.95f}, {0.9f, 0.8f, 1.45f}, kGlass);    // cabin, glazed all round
  addBox(m, {-1.2f, -0.72f, 1.45f}, {0.8f, 0.72f, 1.5f}, paint);    // roof
  normalise(m);
  return m;
}

VehicleModel busModel() {
  VehicleModel m;
  m.height_m = 3.1;
  const glm::vec3 paint{0.75f, 0.62f, 0.05f};
  for (float x : {-3.6f, 3.4f})
    for (float y : {-1.25f, 1.05f}) addBox(m, {x - 0.5f, y, 0.0f}, {x + 0.5f, y + 0.2f, 1.0f}, kTyre);
  addBox(m, {-6.0f, -1.27f, 0.35f}, {6.0f, 1.27f, 1.2f}, paint);
  addBox(m, {-5.9f, -1.25f, 1.2f}, {5.95f, 1.25f, 2.5f}, kGlass);
  addBox(m, {-6.0f, -1.27f, 2.5f}, {6.0f, 1.27f, 3.1f}, paint);
  normalise(m);
  return m;
}

VehicleModel bicycleModel() {
  VehicleModel m;
  m.height_m = 1.75;
  const glm::vec3 frame{0.35f, 0.05f, 0.04f}, jacket{0.05f, 0.10f, 0.25f}, trousers{0.03f, 0.03f, 0.04f};
  const glm::vec3 skin{0.55f, 0.38f, 0.28f};
  for (float x : {-0.55f, 0.55f}) addBox(m, {x - 0.33f, -0.025f, 0.0f}, {x + 0.33f, 0.025f, 0.66f}, kTyre);
  addBox(m, {-0.55f, -0.03f, 0.45f}, {0.55f, 0.03f, 0.55f}, frame);      // top tube
  addBox(m, {0.45f, -0.25f, 0.95f}, {0.55f, 0.25f, 1.0f}, frame);       // handlebar
  addBox(m, {-0.3f, -0.17f, 0.5f}, {-0.05f, 0.17f, 0.95f}, trousers);    // legs
  addBox(m, {-0.25f, -0.2f, 0.95f}, {0.15f, 0.2f, 1.5f}, jacket);        // torso, leaning on
  addBox(m, {-0.06f, -0.1f, 1.52f}, {0.14f, 0.1f, 1.75f}, skin);         // head
  normalise(m);
  return m;
}

VehicleModel signalHeadModel(int lit) {
  VehicleModel m;
  m.height_m = kSignalPoleHeightM;
  const glm::vec3 on[3] = {{1.0f, 0.06f, 0.03f}, {1.0f, 0.55f, 0.02f}, {0.15f, 1.0f, 0.45f}};
  const glm::vec3 off{0.05f, 0.045f, 0.04f}, housing{0.015f, 0.015f, 0.015f};
  addBox(m, {-0.03f, -0.08f, 2.3f}, {0.03f, 0.0f, 2.6f}, housing);      // bracket to the pole
  addBox(m, {-0.16f, -0.25f, 1.98f}, {0.16f, -0.08f, 2.97f}, housing);  // housing
  for (int i = 0; i < 3; ++i) {
    const float z = float(kSignalLensCentreM[i]);
    addBox(m, {-0.1f, -float(kSignalLensFrontM), z - 0.1f}, {0.1f, -0.25f, z + 0.1f}, i == lit ? on[i] : off);
  }
  normalise(m);
  return m;
}

}  // namespace polis
