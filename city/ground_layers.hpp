#pragma once
// Ground layers from OSM records: land use areas, water, road surfaces, sidewalks and paths,
// road markings and bridges, as GPU-ready triangles (CPU-side, no Vulkan).
//
// Layering. Everything lies on the ground plane (or on `ground_height`), lifted by a small
// per-layer offset so that the depth test orders the layers without z-fighting:
//   areas     0.000 m, plus 0.5 mm per area priority step (zones < fields < parks < forest
//             < grass < pitches < parking), so overlapping land uses of different kinds
//             never share a depth; up to 7.5 mm
//   water     0.010 m  water areas, waterways, the sea from coastlines
//   roads     0.030 m  carriageways, unioned per surface material (no overlaps at junctions)
//   paths     0.040 m  sidewalks, footways, cycleways, steps, pedestrian areas; cut away where
//                      they run over a road, so they never overlap road surfaces
//   markings  0.050 m  centre lines, lane dividers, edge lines, zebras, stop lines, arrows
// Bridges are raised by max(layer, 1) x 5 m with ramps at both ends; their decks are road or
// path material at deck height + the same offsets, their sides, undersides and pillars the
// Structures layer. Tunnels are left out. With reversed-Z float depth these offsets are
// resolvable to well beyond 1 km; the engine may add depth bias per layer on top.
#include <cstdint>
#include <functional>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "city/city_mesh.hpp"
#include "city/ground_arrows.hpp"
#include "importers/diagnostics.hpp"
#include "importers/local_bounds.hpp"
#include "importers/osm_import.hpp"

namespace polis {

enum class GroundLayer : uint8_t { Areas, Water, Roads, Paths, Markings, Structures };

inline constexpr double kAreaLayerZ = 0.00;
inline constexpr double kAreaPriorityStepZ = 0.0005;
inline constexpr double kWaterLayerZ = 0.01;
inline constexpr double kRoadLayerZ = 0.03;
inline constexpr double kPathLayerZ = 0.04;
inline constexpr double kMarkingLayerZ = 0.05;

enum class GroundMaterial : uint8_t {
  // Areas, lowest priority first (the order is the z order inside the area layer).
  Residential,
  Commercial,
  Industrial,
  Railway,
  Farmland,
  Meadow,
  Cemetery,
  Allotments,
  Park,
  Forest,
  Scrub,
  Grass,
  Sand,
  Bare,
  Pitch,
  Parking,
  Water,
  // Road surfaces.
  Asphalt,
  Concrete,
  Sett,
  PavingStones,
  Unpaved,
  // Paths.
  Pedestrian,
  Steps,
  Footway,
  Cycleway,
  PathUnpaved,
  Sidewalk,
  // Markings and structures.
  MarkingWhite,
  BridgeStructure,
};
inline constexpr int kGroundMaterialCount = static_cast<int>(GroundMaterial::BridgeStructure) + 1;

// Linear RGB albedo, the colour written into CityVertex::colour.
glm::vec3 groundMaterialColour(GroundMaterial material);
const char* groundMaterialName(GroundMaterial material);
const char* groundLayerName(GroundLayer layer);
// Height offset of a (layer, material) above the ground (the table above); Structures: 0.
double groundLayerZ(GroundLayer layer, GroundMaterial material);

// One contiguous index range of a single layer and material.
struct GroundDraw {
  GroundLayer layer = GroundLayer::Areas;
  GroundMaterial material = GroundMaterial::Grass;
  uint32_t first_index = 0;  // into GroundMesh::indices
  uint32_t index_count = 0;
  // Polygons after union and clipping, counted per 256 m work tile (a polygon crossing tile
  // borders counts once per tile). 0 for markings and structures.
  uint32_t polygon_count = 0;
  double area_m2 = 0;  // of those polygons, as computed by the clipper (0 for markings)
};

struct GroundStats {
  std::size_t roads = 0;            // street ways drawn as carriageways (ground and bridge)
  std::size_t paths = 0;            // street ways drawn as paths
  std::size_t bridges = 0;          // bridge ways raised
  std::size_t tunnels_skipped = 0;  // tunnel ways left out
  std::size_t areas = 0;            // area records drawn
  std::size_t waterways = 0;        // waterway lines drawn
  std::size_t crossings = 0;        // zebra or signal crossings painted
  std::size_t stop_lines = 0;
  std::size_t lane_arrows = 0;   // turn arrows painted (GroundMesh::lane_arrows)
  std::size_t sea_polygons = 0;  // sea from coastlines, inside GroundLayerOptions::sea_extent
  std::size_t pillars = 0;
  double surface_seconds = 0;  // buffering, union, clipping, triangulation (tiled, parallel)
  double marking_seconds = 0;
  double total_seconds = 0;
};

// Contract: triangles are counter-clockwise seen from above (normal up); every vertex has
// building = 0xFFFFFFFF and facade_uv = (-1, -1); draws are sorted by layer, then material.
struct GroundMesh {
  std::vector<CityVertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<GroundDraw> draws;
  glm::vec3 bounds_min{0};
  glm::vec3 bounds_max{0};
  GroundStats stats;
  std::vector<LaneArrow> lane_arrows;  // where each turn arrow was painted, in paint order
};

inline constexpr uint32_t kNoBuilding = 0xFFFFFFFF;

struct GroundLayerOptions {
  // Terrain height (metres, local frame) at (x, y); unset: flat ground at z = 0. When set,
  // polygons are cut into drape_cell_m squares before triangulation and lines into pieces of
  // at most that length, so that each triangle follows the terrain closely (cells are at
  // least 1/64 of a work tile, 4 m).
  std::function<double(double x, double y)> ground_height;
  double drape_cell_m = 25.0;
  bool markings = true;
  // Coastlines become sea inside this rectangle (city/coastline.hpp); invalid (default): none.
  LocalBounds sea_extent{{0, 0}, {0, 0}};
};

// Builds all ground layers from one import. Never throws: streets or areas whose geometry
// cannot be used are reported ("ground-geometry", "way <id>" / "relation <id>") and left out.
GroundMesh buildGroundLayers(const OsmImportResult& osm, Diagnostics& diagnostics,
                             const GroundLayerOptions& options = {});

// One line per draw (layer, material, triangles, area) plus the stats; for logs and tests.
std::string groundSummary(const GroundMesh& mesh);

}  // namespace polis
