#pragma once
// The city model as engine inputs (engine/input/): the one place where CityMesh, facade frames,
// terrain chunks, ground layers, light sources and facade assets become what the renderer
// draws. Every upload path (whole file, streamed pieces, tiles, baked tiles) goes through it.
#include <cstdint>
#include <span>
#include <vector>

#include "city/city_mesh.hpp"
#include "city/ground_layers.hpp"
#include "city/light_sources.hpp"
#include "city/terrain.hpp"
#include "engine/input/detail_mesh.hpp"
#include "engine/input/image.hpp"
#include "engine/renderer.hpp"
#include "scene/city_modules.hpp"
#include "grammar/facade_attributes.hpp"
#include "importers/facade_assets.hpp"

namespace polis {

// Walls are drawn in a bin per building class (its grammar's specialized pipeline) and one for
// walls whose frame names a grammar itself (the unspecialized shader).
inline constexpr uint32_t kNamedGrammarWallBin = grammar::kBuildingClassCount;
inline constexpr uint32_t kWallBinCount = grammar::kBuildingClassCount + 1;
uint32_t wallBin(const FacadeFrame& frame);

// The GPU form of a frame (shaders/shared/facade_layout.h).
gpu::FacadeInstance facadeInstance(const FacadeFrame& frame);

// What a BuildingsInput points at: the city mesh's vertices (CityVertex is the engine's
// MeshVertex) and the rest made for the range.
struct BuildingsUpload {
  std::span<const MeshVertex> vertices;
  std::span<const uint32_t> indices;  // the mesh's own, or `rebased`
  std::vector<uint32_t> rebased;
  std::vector<MeshRange> objects;  // one per building with triangles
  std::vector<gpu::FacadeInstance> walls;
  std::vector<uint8_t> bins;
  BuildingsInput input() const;

  // Moves keep `indices` pointing into `rebased`; a copy would not.
  BuildingsUpload() = default;
  BuildingsUpload(BuildingsUpload&&) = default;
  BuildingsUpload& operator=(BuildingsUpload&&) = default;
  BuildingsUpload(const BuildingsUpload&) = delete;
  BuildingsUpload& operator=(const BuildingsUpload&) = delete;
};
// The buildings of `range` (whole buildings of `mesh`), indices rebased onto the range's
// first vertex.
BuildingsUpload buildingsUpload(const CityMesh& mesh, const CityMeshRange& range);
CityMeshRange wholeMesh(const CityMesh& mesh);

// The renderer's building calls over the city model.
void setCity(Renderer& renderer, const CityMesh& mesh);
void appendCity(Renderer& renderer, const CityMesh& mesh, const CityMeshRange& range);
uint64_t setCityPiece(Renderer& renderer, uint64_t key, const CityMesh& mesh);

// Terrain chunks (none: the flat quad) and ground layers (nullptr: none) as the ground.
void setCityGround(Renderer& renderer, const std::vector<TerrainChunk>& terrain,
                   const GroundMesh* layers);

// The city's lights, switched on per frame by lightIsOn(); `extra` always on.
Light engineLight(const LightSource& light);
void setCityLights(Renderer& renderer, const LightSet& lights,
                   std::span<const LightSource> extra = {});

// Facade detail assets (vertex materials are grammar::Material values, which the detail
// shaders share) and the shop sign icon atlas.
DetailMesh detailMesh(const FacadeAssetMesh& asset);
ImageRgba8 shopSignAtlas();

}  // namespace polis
