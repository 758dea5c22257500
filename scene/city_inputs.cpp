#include "scene/city_inputs.hpp"

#include <algorithm>
#include <memory>

#include "city/shop_icon_atlas.hpp"
#include "grammar/terminal_info.hpp"
#include "shaders/shared/culling.h"
#include "shaders/shared/facade_detail.h"

namespace polis {

// Detail meshes keep the grammar's material ids; the detail shaders light them by these.
static_assert(gpu::kDetailMaterialWall == uint32_t(grammar::Material::Wall));
static_assert(gpu::kDetailMaterialStone == uint32_t(grammar::Material::Stone));
static_assert(gpu::kDetailMaterialGlass == uint32_t(grammar::Material::Glass));
static_assert(gpu::kDetailMaterialFrame == uint32_t(grammar::Material::Frame));
static_assert(gpu::kDetailMaterialDoor == uint32_t(grammar::Material::Door));
static_assert(gpu::kDetailMaterialSign == uint32_t(grammar::Material::Sign));
static_assert(sizeof(FacadeAssetVertex) == sizeof(DetailVertex));
static_assert(kWallBinCount <= gpu::kCullMaxBins);

uint32_t wallBin(const FacadeFrame& frame) {
  if (frame.grammar != 0) return kNamedGrammarWallBin;
  return std::min(static_cast<uint32_t>(frame.attributes.building_class),
                  grammar::kBuildingClassCount - 1);
}

gpu::FacadeInstance facadeInstance(const FacadeFrame& frame) {
  const grammar::FacadeAttributes& a = frame.attributes;
  gpu::FacadeInstance g{};
  g.start = glm::vec4(frame.start_base, frame.end_top.z);
  g.end = glm::vec4(frame.end_top.x, frame.end_top.y, static_cast<float>(frame.width_m),
                    static_cast<float>(frame.height_m));
  // The grammar's storeys (attributes.levels), so GPU and CPU evaluators lay out the same floors.
  g.colour = glm::vec4(frame.wall_colour, std::max(a.levels, 1.0f));
  const uint32_t entrances = std::min(a.entrance_count, grammar::kMaxEntrancesPerFacade);
  g.ids = glm::uvec4(frame.grammar, a.seed, 0u,
                     entrances | ((a.entrance_main_mask & 0xFu) << 4) |
                         (frame.building << gpu::kFacadeBuildingShift));
  // The table's attributes where it puts them (its static_asserts keep every valid value
  // within its bits).
  for (uint32_t i = 0; i < grammar::kWallAttributeCount; ++i) {
    const grammar::WallAttributeInfo& info = grammar::kWallAttributes[i];
    g.ids[static_cast<int>(info.component)] |= (grammar::wallAttributeValue(a, i) & info.mask())
                                               << info.shift;
  }
  g.entrances = glm::vec4(-1.0f);
  for (uint32_t i = 0; i < entrances; ++i) g.entrances[static_cast<int>(i)] = a.entrance_u[i];
  return g;
}

BuildingsInput BuildingsUpload::input() const {
  return {{vertices, indices, objects}, {walls, bins, kWallBinCount}};
}

CityMeshRange wholeMesh(const CityMesh& mesh) {
  return {0, mesh.vertices.size(), 0, mesh.indices.size(), 0, mesh.facades.size()};
}

BuildingsUpload buildingsUpload(const CityMesh& mesh, const CityMeshRange& range) {
  BuildingsUpload up;
  up.vertices = std::span<const MeshVertex>(mesh.vertices.data() + range.first_vertex,
                                           range.vertex_count);
  // Each piece is its own vertex buffer, so its indices are rebased onto it.
  const auto base = static_cast<uint32_t>(range.first_vertex);
  up.indices = std::span<const uint32_t>(mesh.indices.data() + range.first_index, range.index_count);
  if (base != 0) {
    up.rebased.resize(range.index_count);
    for (std::size_t i = 0; i < range.index_count; ++i) up.rebased[i] = up.indices[i] - base;
    up.indices = up.rebased;
  }
  // Each building's indices, relative to the range: the objects the GPU culls.
  const std::size_t end = range.first_index + range.index_count;
  for (const BuildingDraw& b : mesh.buildings) {
    if (b.index_count == 0 || b.first_index < range.first_index || b.first_index >= end) continue;
    up.objects.push_back({static_cast<uint32_t>(b.first_index - range.first_index), b.index_count});
  }
  up.walls.reserve(range.facade_count);
  up.bins.reserve(range.facade_count);
  for (std::size_t f = range.first_facade; f < range.first_facade + range.facade_count; ++f) {
    up.walls.push_back(facadeInstance(mesh.facades[f]));
    up.bins.push_back(static_cast<uint8_t>(wallBin(mesh.facades[f])));
  }
  return up;
}

void setCity(Renderer& renderer, const CityMesh& mesh) {
  setBuildings(renderer, buildingsUpload(mesh, wholeMesh(mesh)).input());
}

void appendCity(Renderer& renderer, const CityMesh& mesh, const CityMeshRange& range) {
  appendBuildings(renderer, buildingsUpload(mesh, range).input());
}

uint64_t setCityPiece(Renderer& renderer, uint64_t key, const CityMesh& mesh) {
  return setBuildingsPiece(renderer, key, buildingsUpload(mesh, wholeMesh(mesh)).input());
}

void setCityGround(Renderer& renderer, const std::vector<TerrainChunk>& terrain,
                   const GroundMesh* layers) {
  // All chunks in one mesh, each chunk with triangles one object.
  std::vector<MeshVertex> terrain_vertices;
  std::vector<uint32_t> terrain_indices;
  std::vector<MeshRange> chunks;
  std::size_t vertex_count = 0, index_count = 0;
  for (const TerrainChunk& chunk : terrain) {
    vertex_count += chunk.vertices.size();
    index_count += chunk.indices.size();
  }
  terrain_vertices.reserve(vertex_count);
  terrain_indices.reserve(index_count);
  for (const TerrainChunk& chunk : terrain) {
    if (chunk.indices.empty()) continue;
    const auto base = static_cast<uint32_t>(terrain_vertices.size());
    chunks.push_back({static_cast<uint32_t>(terrain_indices.size()),
                      static_cast<uint32_t>(chunk.indices.size())});
    terrain_vertices.insert(terrain_vertices.end(), chunk.vertices.begin(), chunk.vertices.end());
    for (uint32_t i : chunk.indices) terrain_indices.push_back(base + i);
  }
  const MeshInput relief{terrain_vertices, terrain_indices, chunks};

  std::vector<LayerDraw> draws;
  LayeredMeshInput ground;
  if (layers) {
    for (const GroundDraw& d : layers->draws)
      draws.push_back({d.first_index, d.index_count, d.layer == GroundLayer::Structures});
    ground = {layers->vertices, layers->indices, draws, layers->bounds_min, layers->bounds_max};
  }
  setGround(renderer, {terrain.empty() ? nullptr : &relief, layers ? &ground : nullptr});
}

Light engineLight(const LightSource& light) {
  return {light.position,  light.colour,         light.intensity,      light.range_m,
          light.direction, light.spot_outer_deg, light.spot_inner_deg, light.glow_radius_m};
}

void setCityLights(Renderer& renderer, const LightSet& lights, std::span<const LightSource> extra) {
  std::vector<Light> shaded, always;
  for (const LightSource& light : lights.lights) shaded.push_back(engineLight(light));
  for (const LightSource& light : extra) always.push_back(engineLight(light));
  // The switch keeps its own copy: the renderer asks it on later frames.
  auto set = std::make_shared<const LightSet>(lights);
  renderer.setLights(
      shaded,
      [set](std::size_t i, float night, float hour, int weekday) {
        return lightIsOn(*set, set->lights[i], night, hour, weekday);
      },
      always);
}

DetailMesh detailMesh(const FacadeAssetMesh& asset) {
  DetailMesh mesh;
  mesh.vertices.reserve(asset.vertices.size());
  for (const FacadeAssetVertex& v : asset.vertices)
    mesh.vertices.push_back({v.position, v.normal, v.material});
  mesh.indices = asset.indices;
  mesh.bounds_min = asset.bounds_min;
  mesh.bounds_max = asset.bounds_max;
  return mesh;
}

ImageRgba8 shopSignAtlas() {
  IconAtlas atlas = makeShopIconAtlas();
  return {atlas.width, atlas.height, std::move(atlas.rgba)};
}

}  // namespace polis
