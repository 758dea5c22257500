// buildGroundLayers: street centrelines and area records -> unioned, clipped polygons per
// (layer, material) -> triangles; then bridges and markings as explicit quads.
#include "city/ground_layers.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "city/coastline.hpp"
#include "city/ground_builder.hpp"

namespace polis {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kCycleTrackWidthM = 1.6;
// Nothing on a city's ground spans this far; a feature that does has a broken coordinate.
constexpr double kMaxFeatureExtentM = 500e3;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

bool finite(glm::dvec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

double extentOf(const std::vector<glm::dvec2>& points) {
  glm::dvec2 lo(INFINITY), hi(-INFINITY);
  for (const auto& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return points.empty() ? 0.0 : std::max(hi.x - lo.x, hi.y - lo.y);
}

std::string extentMessage(double extent_m) {
  return "spans " + std::to_string(static_cast<long long>(extent_m / 1000)) +
         " km, a broken coordinate; left out";
}

std::string whereOf(const StreetWay& way) { return "way " + std::to_string(way.osm_id); }

std::string whereOfArea(const AreaRecord& area) {
  return (area.osm_type == OsmType::Way ? "way " : "relation ") + std::to_string(area.osm_id);
}

// Street centrelines and the arc length of each node; unusable streets get an empty line.
void prepareStreets(GroundContext& ctx) {
  const auto& streets = ctx.osm.streets;
  const auto& nodes = ctx.osm.street_nodes;
  ctx.graph = buildStreetGraph(streets, nodes.size());
  ctx.lines.resize(streets.size());
  ctx.node_s.resize(streets.size());
  for (uint32_t w = 0; w < streets.size(); ++w) {
    const StreetWay& way = streets[w];
    if (!(way.width_m > 0) || way.width_m > 100.0) {
      ctx.diagnostics.warn("ground-geometry", whereOf(way),
                           "width " + std::to_string(way.width_m) + " m is unusable; left out");
      continue;
    }
    std::vector<glm::dvec2> points;
    points.reserve(way.nodes.size());
    bool ok = way.nodes.size() >= 2;
    for (uint32_t n : way.nodes) {
      if (n >= nodes.size() || !finite(nodes[n].position)) {
        ok = false;
        break;
      }
      points.push_back(nodes[n].position);
    }
    if (ok && extentOf(points) > kMaxFeatureExtentM) {
      ctx.diagnostics.warn("ground-geometry", whereOf(way), extentMessage(extentOf(points)));
      continue;
    }
    if (ok) ctx.lines[w] = makePolyline(points);
    if (!ok || ctx.lines[w].points.empty()) {
      ctx.lines[w] = {};
      ctx.diagnostics.warn("ground-geometry", whereOf(way),
                           "fewer than 2 distinct valid nodes; left out");
      continue;
    }
    auto& s = ctx.node_s[w];
    s.resize(points.size());
    s[0] = 0;
    for (std::size_t i = 1; i < points.size(); ++i) {
      s[i] = s[i - 1] + glm::length(points[i] - points[i - 1]);
    }
  }
}

// A strip beside a road between lateral offsets [offset, offset + width] on one side.
void addStrip(GroundContext& ctx, const Polyline& line, double side, double offset, double width,
              GroundMaterial material) {
  const auto centre = offsetSection(line, 0, line.length(), side * (offset + width * 0.5));
  ctx.surface(GroundLayer::Paths, material).addLine(centre, width * 0.5);
}

// Radius of the disc that closes a carriageway's butt end at its node `i` (first or last):
// the way's own half width at dead ends and junctions (a round cap); at a plain continuation
// into one other way (a bridge deck included) the narrower half width, which fills the wedge
// between the two ends without a bulge where the width changes; none where the road goes on
// only as a tunnel, so that the ground surface ends flush with the portal.
double endCapRadius(const GroundContext& ctx, uint32_t w, uint32_t i) {
  const auto& streets = ctx.osm.streets;
  const double half = streets[w].width_m * 0.5;
  int others = 0, continuing = 0;
  bool tunnel = false;
  double other_half = half;
  for (const auto& inc : ctx.graph.at(streets[w].nodes[i])) {
    if (inc.way == w && inc.index == i) continue;
    const StreetWay& other = streets[inc.way];
    if (!isVehicleRoad(other.road_class) || ctx.lines[inc.way].points.empty()) continue;
    if (other.tunnel) {
      tunnel = true;
      continue;
    }
    ++others;
    const bool at_end = inc.index == 0 || inc.index + 1 == other.nodes.size();
    continuing += at_end;
    other_half = other.width_m * 0.5;
  }
  if (others == 0) return tunnel ? 0.0 : half;
  if (others == 1 && continuing == 1) return std::min(half, other_half);
  return half;
}

void addAreasAndWater(GroundContext& ctx) {
  for (const AreaRecord& area : ctx.osm.areas) {
    const GroundMaterial material = areaMaterial(area.kind);
    auto& surface = ctx.surface(areaLayer(area.kind), material);
    bool any = false;
    for (const Polygon& polygon : area.polygons) {
      const bool usable = polygon.outer.size() >= 3 &&
                          std::all_of(polygon.outer.begin(), polygon.outer.end(), finite);
      if (!usable) continue;
      if (extentOf(polygon.outer) > kMaxFeatureExtentM) {
        ctx.diagnostics.warn("ground-geometry", whereOfArea(area),
                             extentMessage(extentOf(polygon.outer)));
        continue;
      }
      Polygon clean{polygon.outer, {}};
      for (const Ring& hole : polygon.holes) {
        if (hole.size() >= 3 && std::all_of(hole.begin(), hole.end(), finite)) {
          clean.holes.push_back(hole);
        }
      }
      surface.shapes.push_back(clip::polygonPaths(clean));
      any = true;
    }
    if (any) {
      ++ctx.stats.areas;
    } else {
      ctx.diagnostics.warn("ground-geometry", whereOfArea(area), "no usable ring; left out");
    }
  }
  const SeaResult sea = seaPolygons(ctx.osm.coastlines, ctx.options.sea_extent, ctx.diagnostics);
  for (const Polygon& polygon : sea.polygons) {
    ctx.surface(GroundLayer::Water, GroundMaterial::Water).shapes.push_back(clip::polygonPaths(polygon));
  }
  ctx.stats.sea_polygons = sea.polygons.size();
  for (const WaterwayRecord& waterway : ctx.osm.waterways) {
    if (waterway.tunnel) continue;
    const Polyline line = makePolyline(waterway.points);
    if (line.points.empty() || !(waterway.width_m > 0) || waterway.width_m > 1000.0 ||
        extentOf(line.points) > kMaxFeatureExtentM) {
      ctx.diagnostics.warn("ground-geometry", "way " + std::to_string(waterway.osm_id),
                           "waterway without usable line or width; left out");
      continue;
    }
    ctx.surface(GroundLayer::Water, GroundMaterial::Water)
        .addLine(line.points, waterway.width_m * 0.5);
    ++ctx.stats.waterways;
  }
}

}  // namespace

void addStreetSurfaces(GroundContext& ctx) {
  const auto& streets = ctx.osm.streets;
  for (uint32_t w = 0; w < streets.size(); ++w) {
    const StreetWay& way = streets[w];
    const Polyline& line = ctx.lines[w];
    if (line.points.empty()) continue;
    if (way.tunnel) {
      ++ctx.stats.tunnels_skipped;
      continue;
    }
    const bool road = isVehicleRoad(way.road_class);
    ++(road ? ctx.stats.roads : ctx.stats.paths);
    if (way.bridge) {
      addBridge(ctx, w);
      ++ctx.stats.bridges;
      continue;
    }
    const double half = way.width_m * 0.5;
    if (!road) {
      ctx.surface(GroundLayer::Paths, pathMaterial(way)).addLine(line.points, half);
      continue;
    }
    auto& surface = ctx.surface(GroundLayer::Roads, roadMaterial(way));
    surface.addLine(line.points, half, false);
    for (const uint32_t i : {0u, static_cast<uint32_t>(way.nodes.size() - 1)}) {
      const double radius = endCapRadius(ctx, w, i);
      if (radius > 0)
        surface.shapes.push_back(clip::disc(ctx.osm.street_nodes[way.nodes[i]].position, radius));
    }
    for (const double side : {1.0, -1.0}) {
      const bool left = side > 0;
      double offset = half;
      if (left ? hasLeft(way.cycleway_track) : hasRight(way.cycleway_track)) {
        addStrip(ctx, line, side, offset, kCycleTrackWidthM, GroundMaterial::Cycleway);
        offset += kCycleTrackWidthM;
      }
      if (left ? hasLeft(way.sidewalk) : hasRight(way.sidewalk)) {
        addStrip(ctx, line, side, offset, way.sidewalk_width_m, GroundMaterial::Sidewalk);
      }
    }
  }
}

GroundMesh buildGroundLayers(const OsmImportResult& osm, Diagnostics& diagnostics,
                             const GroundLayerOptions& options) {
  const auto start = Clock::now();
  GroundContext ctx(osm, options, diagnostics);
  prepareStreets(ctx);
  computeBridgeProfiles(ctx);
  addAreasAndWater(ctx);
  addStreetSurfaces(ctx);
  ctx.stats.surface_seconds = resolveSurfaces(ctx).first;

  const auto marking_start = Clock::now();
  if (options.markings) addMarkings(ctx);
  ctx.stats.marking_seconds = secondsSince(marking_start);

  GroundMesh mesh = ctx.builder.finish();
  mesh.stats = ctx.stats;
  mesh.stats.lane_arrows = ctx.lane_arrows.size();
  mesh.lane_arrows = std::move(ctx.lane_arrows);
  mesh.stats.total_seconds = secondsSince(start);
  return mesh;
}

std::string groundSummary(const GroundMesh& mesh) {
  std::string out;
  char line[256];
  for (const GroundDraw& d : mesh.draws) {
    std::snprintf(line, sizeof line, "  %-10s %-16s %8u triangles %6u polygons %12.0f m2\n",
                  groundLayerName(d.layer), groundMaterialName(d.material), d.index_count / 3,
                  d.polygon_count, d.area_m2);
    out += line;
  }
  const GroundStats& s = mesh.stats;
  std::snprintf(line, sizeof line,
                "ground: %zu vertices, %zu triangles; roads %zu, paths %zu, bridges %zu, "
                "tunnels skipped %zu, areas %zu, waterways %zu, crossings %zu, stop lines %zu, "
                "turn arrows %zu, pillars %zu, sea polygons %zu\n",
                mesh.vertices.size(), mesh.indices.size() / 3, s.roads, s.paths, s.bridges,
                s.tunnels_skipped, s.areas, s.waterways, s.crossings, s.stop_lines, s.lane_arrows,
                s.pillars, s.sea_polygons);
  out += line;
  std::snprintf(line, sizeof line, "ground time: surfaces %.3f s, markings %.3f s, total %.3f s\n",
                s.surface_seconds, s.marking_seconds, s.total_seconds);
  out += line;
  return out;
}

}  // namespace polis
