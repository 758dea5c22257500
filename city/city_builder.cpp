// Records -> one CityMesh: walls with facade frames, roofs, floors; warnings for bad input.
#include "city/city_builder.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

#include "city/wall_attributes.hpp"
#include "city/footprint.hpp"
#include "city/roof_geometry.hpp"
#include "city/terrain.hpp"
#include "city/triangulate.hpp"

namespace polis {
namespace {

constexpr double kMinWallM = 0.01;  // lower walls are not drawn (a roof-only building part)
constexpr double kMinEdgeM = 1e-6;
// Roof vertices may sit this far outside [eaves, ridge] from rounding (metres).
constexpr double kRoofSlackM = 1e-4;
// Smooth roofs keep shared normals only where faces meet at less than 60 degrees.
constexpr double kCreaseCos = 0.5;
// Building parts whose bounding boxes come this close count as one building for the base:
// parts share edges, so touching is the test, with room for rounding in the source data.
constexpr double kPartTouchM = 0.05;

bool finite(const glm::dvec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

std::string describe(const std::exception& e) { return e.what(); }

glm::dvec3 surfaceNormal(const roof::Surface& s) {
  if (s.normal) return *s.normal;
  glm::dvec3 sum(0);
  for (const auto& t : s.triangles) {
    sum += glm::cross(s.vertices[t[1]] - s.vertices[t[0]], s.vertices[t[2]] - s.vertices[t[0]]);
  }
  const double len = glm::length(sum);
  return len > 1e-12 ? sum / len : glm::dvec3(0, 0, 1);
}

class Emitter {
 public:
  Emitter(CityMesh& mesh, uint32_t building, glm::dvec2 offset)
      : m_mesh(mesh), m_building(building), m_offset(offset.x, offset.y, 0) {}

  void surface(const roof::Surface& s, glm::vec3 colour) {
    const auto base = static_cast<uint32_t>(m_mesh.vertices.size());
    const glm::dvec3 flat = surfaceNormal(s);
    std::vector<glm::dvec3> normals;
    if (s.smooth) {
      // Area-weighted vertex normals: curved roofs shade smoothly across their facets.
      normals.assign(s.vertices.size(), glm::dvec3(0));
      for (const auto& t : s.triangles) {
        const glm::dvec3 n =
            glm::cross(s.vertices[t[1]] - s.vertices[t[0]], s.vertices[t[2]] - s.vertices[t[0]]);
        for (uint32_t v : t) normals[v] += n;
      }
      for (auto& n : normals) {
        const double len = glm::length(n);
        n = len > 1e-12 ? n / len : flat;
      }
    }
    for (std::size_t v = 0; v < s.vertices.size(); ++v) {
      const glm::dvec3 n = s.smooth ? normals[v] : flat;
      m_mesh.vertices.push_back(
          {glm::vec3(s.vertices[v] + m_offset), glm::vec3(n), colour, glm::vec2(-1), m_building});
    }
    for (const auto& t : s.triangles) {
      uint32_t corner[3] = {base + t[0], base + t[1], base + t[2]};
      if (s.smooth) {
        // Crease: a corner whose averaged normal turns too far from its face (a dome on a
        // spiky outline) gets its own vertex with the face normal.
        const glm::dvec3 n =
            glm::cross(s.vertices[t[1]] - s.vertices[t[0]], s.vertices[t[2]] - s.vertices[t[0]]);
        const double len = glm::length(n);
        for (int k = 0; k < 3 && len > 1e-12; ++k) {
          if (glm::dot(normals[t[k]], n / len) >= kCreaseCos) continue;
          corner[k] = static_cast<uint32_t>(m_mesh.vertices.size());
          m_mesh.vertices.push_back({glm::vec3(s.vertices[t[k]] + m_offset), glm::vec3(n / len),
                                     colour, glm::vec2(-1), m_building});
        }
      }
      m_mesh.indices.insert(m_mesh.indices.end(), {corner[0], corner[1], corner[2]});
    }
  }

  // `attributes`: what all the building's walls share (buildingFacadeAttributes).
  void walls(const Polygon& polygon, const BuildingSpec& spec,
             const grammar::FacadeAttributes& attributes) {
    const double height = spec.wall_top_m - spec.base_m;
    if (height < kMinWallM) return;
    auto ring = [&](const Ring& r) {
      for (std::size_t i = 0; i < r.size(); ++i) {
        const glm::dvec2 a = r[i];
        const glm::dvec2 b = r[(i + 1) % r.size()];
        const double len = glm::length(b - a);
        if (len < kMinEdgeM) continue;
        const glm::dvec2 dir = (b - a) / len;
        // Right of the edge is outside for CCW outer rings and for CW holes (the courtyard).
        const glm::vec3 n(static_cast<float>(dir.y), static_cast<float>(-dir.x), 0.0f);
        auto at = [&](glm::dvec2 p, double z) {
          return glm::vec3(glm::dvec3(p.x, p.y, z) + m_offset);
        };
        FacadeFrame frame;
        frame.start_base = at(a, spec.base_m);
        frame.end_top = at(b, spec.wall_top_m);
        frame.wall_colour = spec.wall_colour;
        frame.origin = glm::dvec3(a.x, a.y, spec.base_m) + m_offset;
        frame.direction = dir;
        frame.normal = n;
        frame.width_m = len;
        frame.height_m = height;
        frame.base_m = spec.base_m;
        frame.building = m_building;
        frame.levels = spec.levels;
        frame.attributes = attributes;
        frame.attributes.width_m = static_cast<float>(len);
        m_mesh.facades.push_back(frame);
      }
    };
    ring(polygon.outer);
    for (const Ring& hole : polygon.holes) ring(hole);
  }

 private:
  CityMesh& m_mesh;
  uint32_t m_building;
  glm::dvec3 m_offset;
};

roof::Surface floorSurface(const Triangulation& tri, double base_m) {
  roof::Surface floor;
  floor.kind = roof::SurfaceKind::Wall;
  floor.normal = glm::dvec3(0, 0, -1);
  for (const auto& p : tri.points) floor.vertices.emplace_back(p.x, p.y, base_m);
  for (const auto& t : tri.triangles) floor.triangles.push_back({t[0], t[2], t[1]});  // face down
  return floor;
}

void checkRoof(const std::vector<roof::Surface>& surfaces, const roof::RoofInput& input) {
  for (const auto& s : surfaces) {
    for (const auto& v : s.vertices) {
      if (!finite(v)) throw roof::RoofError("non-finite roof vertex");
      if (v.z < input.wall_top_m - kRoofSlackM || v.z > input.roof_top_m + kRoofSlackM) {
        throw roof::RoofError("roof vertex outside the eaves-to-ridge range");
      }
    }
  }
}

void buildShapedRoof(const roof::RoofInput& input, std::vector<roof::Surface>& out) {
  switch (input.shape) {
    case RoofShape::Flat:
      roof::buildFlatRoof(input, out);
      return;
    case RoofShape::Gabled:
    case RoofShape::HalfHipped:
    case RoofShape::Skillion:
    case RoofShape::Gambrel:
    case RoofShape::Saltbox:
    case RoofShape::Round:
      roof::buildProfileRoof(input, out);
      return;
    case RoofShape::Hipped:
    case RoofShape::Mansard:
      roof::buildSkeletonRoof(input, out);
      return;
    case RoofShape::Pyramidal:
      if (input.polygon->holes.empty() && roof::buildRadialRoof(input, out)) return;
      roof::buildSkeletonRoof(input, out);
      return;
    case RoofShape::Dome:
    case RoofShape::Onion:
    case RoofShape::Cone:
      if (roof::buildRadialRoof(input, out)) return;
      roof::buildSkeletonRoof(input, out);
      return;
  }
}

// Returns false when the requested shape failed and a flat roof was drawn instead.
bool buildRoof(const roof::RoofInput& input, const std::string& where, Diagnostics& diagnostics,
               std::vector<roof::Surface>& out) {
  if (input.shape == RoofShape::Flat || input.roof_top_m - input.wall_top_m < kMinWallM) {
    roof::RoofInput flat = input;
    flat.roof_top_m = flat.wall_top_m;
    roof::buildFlatRoof(flat, out);
    return true;
  }
  std::string why;
  try {
    buildShapedRoof(input, out);
    checkRoof(out, input);
    return true;
  } catch (const std::exception& e) {
    why = describe(e);  // CGAL failures (std::logic_error) and RoofError alike
  }
  diagnostics.warn(
      "roof-fallback", where,
      std::string(roofShapeName(input.shape)) + " roof failed (" + why + "); drawn flat");
  out.clear();
  roof::RoofInput flat = input;
  flat.roof_top_m = flat.wall_top_m;
  roof::buildFlatRoof(flat, out);
  return false;
}

glm::dvec2 boxCentre(const Ring& ring) {
  glm::dvec2 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (const auto& p : ring) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return 0.5 * (lo + hi);
}

struct Box {
  glm::dvec2 lo{std::numeric_limits<double>::max()};
  glm::dvec2 hi{-std::numeric_limits<double>::max()};
  bool touches(const Box& o) const {
    return lo.x <= o.hi.x + kPartTouchM && o.lo.x <= hi.x + kPartTouchM &&
           lo.y <= o.hi.y + kPartTouchM && o.lo.y <= hi.y + kPartTouchM;
  }
};

int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

std::vector<double> buildingBaseHeights(const std::vector<BuildingRecord>& records,
                                        const Terrain* terrain) {
  std::vector<double> bases(records.size(), 0.0);
  if (!terrain || terrain->isFlat()) return bases;
  std::vector<Box> boxes(records.size());
  for (std::size_t r = 0; r < records.size(); ++r) {
    double lowest = std::numeric_limits<double>::max();
    for (const Polygon& polygon : records[r].polygons) {
      if (polygon.outer.empty()) continue;
      lowest = std::min(lowest, terrain->minHeightUnder(polygon));
      for (const glm::dvec2& p : polygon.outer) {
        boxes[r].lo = glm::min(boxes[r].lo, p);
        boxes[r].hi = glm::max(boxes[r].hi, p);
      }
    }
    // No usable polygon: buildCity skips the record anyway.
    bases[r] = lowest == std::numeric_limits<double>::max() ? 0.0 : lowest;
  }
  // Touching parts: union-find over the parts only (a few hundred even in a large city, so
  // the pairwise test is cheap); outlines and separate buildings keep their own base.
  std::vector<int> parts;
  for (std::size_t r = 0; r < records.size(); ++r)
    if (records[r].is_part && !records[r].polygons.empty()) parts.push_back(static_cast<int>(r));
  std::vector<int> parent(parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) parent[i] = static_cast<int>(i);
  for (std::size_t i = 0; i < parts.size(); ++i)
    for (std::size_t j = i + 1; j < parts.size(); ++j)
      if (boxes[parts[i]].touches(boxes[parts[j]]))
        parent[findRoot(parent, static_cast<int>(i))] = findRoot(parent, static_cast<int>(j));
  std::vector<double> group_base(parts.size(), std::numeric_limits<double>::max());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    double& base = group_base[findRoot(parent, static_cast<int>(i))];
    base = std::min(base, bases[parts[i]]);
  }
  for (std::size_t i = 0; i < parts.size(); ++i)
    bases[parts[i]] = group_base[findRoot(parent, static_cast<int>(i))];
  return bases;
}

bool appendBuilding(const BuildingRecord& record, const BuildingSpec& spec, uint32_t building_index,
                    CityMesh& mesh, const std::string& where, Diagnostics& diagnostics,
                    CityBuildStats* stats) {
  if (!std::isfinite(spec.base_m) || !std::isfinite(spec.wall_top_m) ||
      !std::isfinite(spec.roof_top_m)) {
    diagnostics.warn("bad-geometry", where, "non-finite building heights; building dropped");
    return false;
  }
  if (record.polygons.empty()) {
    diagnostics.warn("bad-geometry", where, "record has no polygon; skipped");
    return false;
  }
  const std::size_t first_vertex = mesh.vertices.size();
  const std::size_t first_index = mesh.indices.size();
  const std::size_t first_facade = mesh.facades.size();
  bool produced = false;
  bool fell_back = false;
  const grammar::FacadeAttributes attributes = buildingFacadeAttributes(record, spec);
  for (const Polygon& source : record.polygons) {
    Polygon polygon = source;
    std::vector<std::string> problems;
    const bool usable = footprint::repairPolygon(polygon, problems);
    for (const auto& p : problems) {
      diagnostics.warn("bad-geometry", where, p + (usable ? "" : "; polygon skipped"));
    }
    if (!usable) continue;
    // Build near the origin: CGAL and the roof maths see small, well-conditioned numbers.
    const glm::dvec2 offset = boxCentre(polygon.outer);
    for (auto& p : polygon.outer) p -= offset;
    for (auto& hole : polygon.holes) {
      for (auto& p : hole) p -= offset;
    }
    Triangulation tri;
    if (!triangulatePolygon(polygon, tri)) {
      diagnostics.warn("bad-geometry", where,
                       "footprint could not be triangulated; polygon skipped");
      continue;
    }
    roof::RoofInput input;
    input.polygon = &polygon;
    input.footprint = &tri;
    input.wall_top_m = spec.wall_top_m;
    input.roof_top_m = spec.roof_top_m;
    input.shape = spec.roof_shape;
    input.direction_deg = spec.roof_direction_deg;
    input.orientation = spec.roof_orientation;
    std::vector<roof::Surface> roof_surfaces;
    fell_back = !buildRoof(input, where, diagnostics, roof_surfaces) || fell_back;

    Emitter emit(mesh, building_index, offset);
    emit.walls(polygon, spec, attributes);
    emit.surface(floorSurface(tri, spec.base_m), spec.wall_colour);
    for (const auto& s : roof_surfaces) {
      emit.surface(s, s.kind == roof::SurfaceKind::Wall ? spec.wall_colour : spec.roof_colour);
    }
    produced = true;
  }
  // Entrances and shops go to the walls actually built (after ring repair, which merges the
  // collinear edges a door node splits a wall into).
  placeEntrancesAndShops(record, std::span(mesh.facades).subspan(first_facade));
  for (std::size_t v = first_vertex; v < mesh.vertices.size(); ++v) {
    const CityVertex& cv = mesh.vertices[v];
    if (!finite(glm::dvec3(cv.position)) || !finite(glm::dvec3(cv.normal))) {
      diagnostics.warn("bad-geometry", where, "non-finite vertex generated; building dropped");
      mesh.vertices.resize(first_vertex);
      mesh.indices.resize(first_index);
      mesh.facades.resize(first_facade);
      return false;
    }
  }
  if (produced && stats) {
    stats->roofs_by_shape[static_cast<int>(fell_back ? RoofShape::Flat : spec.roof_shape)]++;
    if (fell_back) ++stats->roof_fallbacks;
  }
  return produced;
}

CityMesh buildCity(const std::vector<BuildingRecord>& records, const std::string& source,
                   Diagnostics& diagnostics, CityBuildStats* stats, const Terrain* terrain,
                   const CityChunkSink& on_chunk, std::size_t chunk_buildings) {
  return buildCityOnBases(records, buildingBaseHeights(records, terrain), source, diagnostics,
                          stats, on_chunk, chunk_buildings);
}

CityMesh buildCityOnBases(const std::vector<BuildingRecord>& records,
                          std::span<const double> bases, const std::string& source,
                          Diagnostics& diagnostics, CityBuildStats* stats,
                          const CityChunkSink& on_chunk, std::size_t chunk_buildings) {
  CityMesh mesh;
  CityBuildStats local;
  CityBuildStats& s = stats ? *stats : local;
  // Aachen averages 6 walls, 39 vertices and 65 indices per building (mostly flat roofs).
  mesh.vertices.reserve(records.size() * 40);
  mesh.indices.reserve(records.size() * 72);
  mesh.facades.reserve(records.size() * 7);
  mesh.buildings.reserve(records.size());
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  CityMeshRange pending;
  std::size_t pending_buildings = 0;
  auto flush = [&] {
    pending.vertex_count = mesh.vertices.size() - pending.first_vertex;
    pending.index_count = mesh.indices.size() - pending.first_index;
    pending.facade_count = mesh.facades.size() - pending.first_facade;
    if (on_chunk && pending.index_count + pending.facade_count > 0) on_chunk(mesh, pending);
    pending = {mesh.vertices.size(), 0, mesh.indices.size(), 0, mesh.facades.size(), 0};
    pending_buildings = 0;
  };
  for (std::size_t r = 0; r < records.size(); ++r) {
    const BuildingRecord& record = records[r];
    const std::string where = source + (record.osm_type == OsmType::Way ? " way " : " relation ") +
                              std::to_string(record.osm_id);
    const BuildingSpec spec = resolveBuildingSpec(record, where, diagnostics);
    const auto index = static_cast<uint32_t>(mesh.buildings.size());
    const std::size_t first_vertex = mesh.vertices.size();
    const auto first_index = static_cast<uint32_t>(mesh.indices.size());
    const std::size_t first_facade = mesh.facades.size();
    if (!appendBuilding(record, spec, index, mesh, where, diagnostics, &s) ||
        mesh.indices.size() == first_index) {
      ++s.skipped;
      continue;
    }
    // Built at z = 0 (roof maths and facade v stay relative to the base), then stood on the
    // ground; FacadeFrame::base_m stays the height above the ground.
    if (bases[r] != 0.0) {
      const auto dz = static_cast<float>(bases[r]);
      for (std::size_t v = first_vertex; v < mesh.vertices.size(); ++v)
        mesh.vertices[v].position.z += dz;
      for (std::size_t f = first_facade; f < mesh.facades.size(); ++f) {
        FacadeFrame& frame = mesh.facades[f];
        frame.origin.z += bases[r];
        // The same float addition as the vertices above: eaves and wall tops stay bit-equal.
        frame.start_base.z += dz;
        frame.end_top.z += dz;
      }
    }
    BuildingDraw draw;
    draw.osm_id = record.osm_id;
    draw.osm_type = record.osm_type;
    draw.is_part = record.is_part;
    draw.first_index = first_index;
    draw.index_count = static_cast<uint32_t>(mesh.indices.size()) - first_index;
    draw.bounds_min = glm::vec3(std::numeric_limits<float>::max());
    draw.bounds_max = glm::vec3(-std::numeric_limits<float>::max());
    for (std::size_t v = first_vertex; v < mesh.vertices.size(); ++v) {
      draw.bounds_min = glm::min(draw.bounds_min, mesh.vertices[v].position);
      draw.bounds_max = glm::max(draw.bounds_max, mesh.vertices[v].position);
    }
    for (std::size_t f = first_facade; f < mesh.facades.size(); ++f) {
      draw.bounds_min = glm::min(draw.bounds_min, mesh.facades[f].start_base);
      draw.bounds_max = glm::max(draw.bounds_max, mesh.facades[f].end_top);
    }
    lo = glm::min(lo, draw.bounds_min);
    hi = glm::max(hi, draw.bounds_max);
    mesh.buildings.push_back(draw);
    ++s.buildings;
    if (spec.unknown_roof_shape) ++s.unknown_roof_shapes;
    if (on_chunk && ++pending_buildings >= chunk_buildings) flush();
  }
  flush();
  if (!mesh.buildings.empty()) {
    mesh.bounds_min = lo;
    mesh.bounds_max = hi;
  }
  return mesh;
}

}  // namespace polis
