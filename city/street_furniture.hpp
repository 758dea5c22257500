#pragma once
// Street furniture placement: each mapped node (importers/furniture_record.hpp) stands at its
// position on the ground and is turned by its kind's rule, relative to the nearest street
// segment, found through a grid over the segments. Drawn with one instanced mesh per kind.
#include <array>
#include <cstddef>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "city/vegetation.hpp"
#include "importers/furniture_record.hpp"
#include "importers/street_record.hpp"

namespace polis {

enum class FurnitureOrientation : uint8_t {
  FaceRoad,   // front towards the nearest street (benches, post boxes, phones)
  AlongRoad,  // front along the nearest carriageway, facing its traffic (signals)
  Free,       // as the model comes (bollards, hydrants)
};

struct FurnitureStyle {
  float height_m = 1;  // the model is scaled to this height
  FurnitureOrientation orientation = FurnitureOrientation::Free;
  // Turns the model about +Z (counter-clockwise from above) before the rule does: for models
  // whose functional front (a lamp's arm) is not the -Y the rule assumes.
  float yaw_deg = 0;
};
using FurnitureStyles = std::array<FurnitureStyle, kFurnitureKindCount>;

// Heights and rules when the catalogue says nothing about a kind.
FurnitureStyles defaultFurnitureStyles();

struct FurnitureInstance {
  glm::vec3 position{0};   // local metres, foot of the object on the ground
  float height_m = 1;
  float rotation_rad = 0;  // about +Z; 0: the model's front faces -Y (as normalised glTF does)
  FurnitureKind kind = FurnitureKind::Bench;
};

struct FurnitureStats {
  std::array<std::size_t, kFurnitureKindCount> per_kind{};
  std::size_t without_road = 0;  // nothing within reach to turn to: left unturned
};

// Streets farther than this from an object do not orient it.
inline constexpr double kFurnitureRoadReachM = 40;

// Places every record. AlongRoad kinds turn to vehicle roads only, FaceRoad ones to any street.
std::vector<FurnitureInstance> placeFurniture(const std::vector<FurnitureRecord>& records,
                                              const std::vector<StreetWay>& streets,
                                              const std::vector<StreetNode>& street_nodes,
                                              const FurnitureStyles& styles,
                                              const GroundHeightFn& ground_height,
                                              FurnitureStats* stats = nullptr);

// The rotation that turns the model's front (-Y) to `heading` (a direction in the ground plane).
float rotationFacing(glm::dvec2 heading);

}  // namespace polis
