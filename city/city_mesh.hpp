#pragma once
// The generated city as GPU-ready triangle data (still CPU-side, no Vulkan here).
// Coordinates are float32 metres in the scene's local ENU frame (x east, y north, z up);
// a later tiling step rebases them on tile origins.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "importers/building_record.hpp"
#include "importers/diagnostics.hpp"
#include "grammar/facade_attributes.hpp"
#include "shaders/shared/vertex_layout.h"

namespace polis {

// The GPU vertex (shaders/shared/vertex_layout.h), so meshes reach the GPU as they are made.
// facade_uv: (-1, -1) (walls are FacadeFrames, not vertices); building: index into
// CityMesh::buildings.
using CityVertex = gpu::Vertex;

// One wall quad's frame, all the facade grammar needs to lay out floors and windows. Walls
// exist only as frames: the facade module draws each as a quad straight from its corners, so a
// wall costs one FacadeFrame and no vertices (wallTriangles() in city/wall_quads.hpp turns
// them into triangles for exports and mesh checks).
struct FacadeFrame {
  // The quad's corners exactly as the GPU draws them: float32 local metres, rounded once, the
  // same way as the roof vertices they meet at the eaves, so walls and roofs close without
  // cracks. start_base: wall start at the base; end_top: wall end at the eaves.
  glm::vec3 start_base{0};
  glm::vec3 end_top{0};
  glm::dvec3 origin;     // bottom-left corner (start of the wall edge at wall base height)
  glm::dvec2 direction;  // unit vector along the wall, outer rings counter-clockwise
  glm::vec3 normal;      // unit, outward, horizontal
  double width_m = 0;
  double height_m = 0;   // wall base to eaves
  double base_m = 0;     // wall base above ground (min_height)
  uint32_t building = 0;
  float levels = 0;      // floors on this wall (building:levels - building:min_level)
  glm::vec3 wall_colour{0.8f};  // linear RGB (building:colour or the type's default)
  // 0: the grammar the library picks for attributes.building_class; else 1 + a grammar id.
  uint32_t grammar = 0;
  // Everything the grammar may ask: size, storeys, seed, class, shop, material, entrances.
  grammar::FacadeAttributes attributes;
};

struct BuildingDraw {
  int64_t osm_id = 0;
  OsmType osm_type = OsmType::Way;
  bool is_part = false;
  uint32_t first_index = 0;  // into CityMesh::indices
  uint32_t index_count = 0;
  glm::vec3 bounds_min{0};
  glm::vec3 bounds_max{0};
};

// A contiguous piece of a CityMesh: whole buildings whose indices refer only to vertices in
// [first_vertex, first_vertex + vertex_count), numbered as in the whole mesh.
struct CityMeshRange {
  std::size_t first_vertex = 0, vertex_count = 0;
  std::size_t first_index = 0, index_count = 0;
  std::size_t first_facade = 0, facade_count = 0;  // the same buildings' walls
};

struct CityMesh {
  std::vector<CityVertex> vertices;
  std::vector<uint32_t> indices;  // triangle list, counter-clockwise seen from outside
  std::vector<BuildingDraw> buildings;
  std::vector<FacadeFrame> facades;
  glm::vec3 bounds_min{0};
  glm::vec3 bounds_max{0};
};

}  // namespace polis
