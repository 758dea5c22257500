#pragma once
// Low-poly vehicle models made here (no asset files): a car is a body on four wheels with a
// glazed cabin, a bus a long box with a window band, a bicycle two thin wheels under a rider;
// cars in a few body colours of a European
// street, so traffic is not one colour. Normalised for InstancedMesh: base at the origin,
// 1 unit tall, forward along +X, Z up.
#include <array>
#include <cstdint>
#include <vector>

#include "engine/input/mesh.hpp"

namespace polis {

struct VehicleModel {
  std::vector<MeshVertex> vertices;
  std::vector<uint32_t> indices;
  double height_m = 1.5;  // the real height the unit model stands for
};

inline constexpr int kCarColours = 6;
// Cars in colour c (0 .. kCarColours-1): white, black, silver, dark blue, red, grey.
VehicleModel carModel(int colour);
VehicleModel busModel();
// 1.7 m long with its rider (1.75 m tall), as SUMO's bicycle.
VehicleModel bicycleModel();
// A signal head on a signal's pole, facing -Y, at eye level as German poles carry one below
// the main head: black housing, three lenses (red on top), lens `lit` (0 red, 1 amber,
// 2 green) bright, the others dark. Normalised to the signal's 3.5 m, so that it is placed
// with the signal's own placement.
inline constexpr double kSignalPoleHeightM = 3.5;
inline constexpr double kSignalLensCentreM[3] = {2.80, 2.475, 2.15};
inline constexpr double kSignalLensFrontM = 0.26;  // ahead of the pole's axis
VehicleModel signalHeadModel(int lit);

}  // namespace polis
