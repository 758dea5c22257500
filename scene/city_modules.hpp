#pragma once
// How a city occupies the engine's modules: its buildings are two modules that always change
// together (roofs and floors in BuildingsModule, walls in FacadeModule), and its ground is the
// terrain or, without one, the flat quad under the buildings and the ground layers, resized
// as the city grows. Every upload path (city_inputs.hpp) goes through these calls.
#include <cstdint>

#include "engine/input/mesh.hpp"
#include "engine/input/walls.hpp"
#include "engine/renderer.hpp"

namespace polis {

// Buildings: their roofs and floors as a mesh whose objects are the buildings, and their walls.
struct BuildingsInput {
  MeshInput mesh;
  WallsInput walls;
};

// Drops the current buildings; the facade shaders and assets stay.
void beginBuildings(Renderer& renderer);
// One piece (whole buildings) through the staging ring without waiting, while the caller goes
// on generating the rest.
void appendBuildings(Renderer& renderer, const BuildingsInput& buildings);
// beginBuildings then appendBuildings.
void setBuildings(Renderer& renderer, const BuildingsInput& buildings);
// The buildings become the piece called `key` (a tile), replacing the piece of that key in
// the draw order; an empty mesh and no wall removes it. Replaced buffers go once the GPU
// finished copying into them (no host wait). Returns the device bytes allocated for the piece,
// what a memory budget counts. When device memory runs out (GpuMemoryExhausted, passed on),
// the piece of that key is gone from both modules.
uint64_t setBuildingsPiece(Renderer& renderer, uint64_t key, const BuildingsInput& buildings);
void removeBuildingsPiece(Renderer& renderer, uint64_t key);

// The ground; both pointers need only stay valid during the call.
struct GroundInput {
  // A relief whose objects are its chunks; nullptr: the flat quad under the buildings.
  const MeshInput* terrain = nullptr;
  // Ground layers draped on that ground; nullptr or no index: none.
  const LayeredMeshInput* layers = nullptr;
};
// Replaces the ground; before or after the buildings.
void setGround(Renderer& renderer, const GroundInput& ground);

}  // namespace polis
