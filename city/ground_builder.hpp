#pragma once
// Internals of buildGroundLayers, private to city/: the per-material triangle buckets, the
// shared context of the stages (surfaces, bridges, markings) and the tag -> material rules.
#include <array>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <map>
#include <unordered_map>
#include <utility>
#include <vector>

#include "city/ground_arrows.hpp"
#include "city/ground_clip.hpp"
#include "city/ground_layers.hpp"
#include "city/polyline.hpp"
#include "city/street_graph.hpp"
#include "importers/street_lanes.hpp"
#include "city/triangulate.hpp"

namespace polis {

// Triangles collected per (layer, material) and concatenated in draw order by finish().
class GroundMeshBuilder {
 public:
  explicit GroundMeshBuilder(const GroundLayerOptions& options) : m_options(options) {}

  // Terrain height at p; 0 without GroundLayerOptions::ground_height.
  double groundAt(glm::dvec2 p) const;
  bool draped() const { return static_cast<bool>(m_options.ground_height); }

  // A triangulated polygon lying `z_offset` above the (draped) ground.
  void addTriangulation(GroundLayer layer, GroundMaterial material, const Triangulation& tri,
                        double z_offset);
  // A planar quad, corners counter-clockwise seen from the side its normal points to,
  // absolute heights.
  void addQuad(GroundLayer layer, GroundMaterial material, const std::array<glm::dvec3, 4>& q);
  // A triangle, corners counter-clockwise seen from above, absolute heights.
  void addTriangle(GroundLayer layer, GroundMaterial material,
                   const std::array<glm::dvec3, 3>& t);
  void addPolygonStats(GroundLayer layer, GroundMaterial material, std::size_t polygons,
                       double area_m2);
  // Room for this many more vertices and indices, so that large layers grow once.
  void reserve(GroundLayer layer, GroundMaterial material, std::size_t vertices,
               std::size_t indices);

  GroundMesh finish();

 private:
  struct Bucket {
    std::vector<CityVertex> vertices;
    std::vector<uint32_t> indices;
    std::size_t polygons = 0;
    double area_m2 = 0;
  };
  Bucket& bucket(GroundLayer layer, GroundMaterial material);

  const GroundLayerOptions& m_options;
  std::map<std::pair<GroundLayer, GroundMaterial>, Bucket> m_buckets;
};

// Surfaces of one (layer, material) before union: lines still to be buffered (in parallel,
// by resolveSurfaces) and shapes (polygons with holes as clipper paths).
struct SurfaceInput {
  struct Line {
    std::vector<glm::dvec2> points;
    double half_width_m;
    bool round_ends;
  };
  std::vector<Line> lines;
  std::vector<clip::Paths> shapes;
  void addLine(std::vector<glm::dvec2> points, double half_width_m, bool round_ends = true) {
    lines.push_back({std::move(points), half_width_m, round_ends});
  }
};

// Height profile of a street's surface along its arc length: ground level, or a bridge deck.
// Bridge ways joined end to end form one chain (a long bridge is often split where its tags
// change) that rises by `rise` over a ramp of length `ramp` at both chain ends, above a base
// interpolated between the ground heights at the chain ends.
struct DeckProfile {
  bool raised = false;
  double chain_length = 0;
  double chain_offset = 0;  // chain arc length at the way's first node (last when reversed)
  bool reversed = false;    // the way runs against the chain's direction
  double way_length = 0;
  double rise = 0;
  double ramp = 0;
  double base_start = 0;  // ground height at the chain's start and end
  double base_end = 0;
  double chainS(double s) const {
    return reversed ? chain_offset + way_length - s : chain_offset + s;
  }
  // Absolute deck height at the way's arc length s.
  double at(double s) const;
  // Height above the base at chain arc length c.
  double riseAt(double c) const;
};

struct GroundContext {
  GroundContext(const OsmImportResult& osm_in, const GroundLayerOptions& options_in,
                Diagnostics& diagnostics_in)
      : osm(osm_in), options(options_in), diagnostics(diagnostics_in), builder(options_in) {}

  const OsmImportResult& osm;
  const GroundLayerOptions& options;
  Diagnostics& diagnostics;
  StreetGraph graph;
  std::vector<Polyline> lines;              // per street; empty when unusable
  std::vector<std::vector<double>> node_s;  // per street: arc length at each of its nodes
  std::vector<DeckProfile> decks;           // per street
  std::map<std::pair<GroundLayer, GroundMaterial>, SurfaceInput> surfaces;
  GroundMeshBuilder builder;
  GroundStats stats;
  std::vector<LaneArrow> lane_arrows;

  SurfaceInput& surface(GroundLayer layer, GroundMaterial material) {
    return surfaces[{layer, material}];
  }
  bool drawn(uint32_t way) const { return !lines[way].points.empty() && !osm.streets[way].tunnel; }
  // Absolute height of street `way`'s surface at p (arc length s), before layer offsets.
  double surfaceZ(uint32_t way, glm::dvec2 p, double s) const {
    return decks[way].raised ? decks[way].at(s) : builder.groundAt(p);
  }
};

// Distance from a signal, stop sign or junction node back to the stop line of a road that
// ends there (clear of the crossing and the junction's area).
double stopLineDistance(const GroundContext& ctx, uint32_t node);

// Stages, in the order buildGroundLayers runs them.
void computeBridgeProfiles(GroundContext& ctx);  // fills ctx.decks
void addStreetSurfaces(GroundContext& ctx);      // ground roads and paths into ctx.surfaces
// Buffers, unions and clips ctx.surfaces per work tile, triangulates the pieces into
// ctx.builder; returns the seconds spent on polygons and on triangulation.
std::pair<double, double> resolveSurfaces(GroundContext& ctx);
void addBridge(GroundContext& ctx, uint32_t way);  // deck, sides, pillars straight to builder
void addMarkings(GroundContext& ctx);
// Turn arrows (city/ground_arrows.hpp) into ctx.builder and `arrows`; called by addMarkings
// with the arc lengths of the crossings painted on each way, which arrows keep clear of.
void addLaneArrows(GroundContext& ctx,
                   const std::unordered_map<uint32_t, std::vector<double>>& crossings_by_way,
                   std::vector<LaneArrow>& arrows);

// Tag -> material rules.
GroundMaterial roadMaterial(const StreetWay& way);
GroundMaterial pathMaterial(const StreetWay& way);
GroundMaterial areaMaterial(AreaKind kind);
// Layer an area kind is drawn in (pedestrian squares with paths, road areas with roads).
GroundLayer areaLayer(AreaKind kind);
// Priority within the area layer: index into the area block of GroundMaterial.
inline int areaPriority(GroundMaterial material) { return static_cast<int>(material); }

}  // namespace polis
