// Surfaces -> triangles: lines buffered one by one, every shape binned into square work
// tiles, and per tile the union of each (layer, material), the precedence cuts between
// materials, and the CGAL triangulation. Clipper's sweep slows down badly on one city-wide
// polygon with thousands of holes (the road network); 256 m tiles keep every operation small
// and let two threads share the work. Tiles are anchored at the data's south-west corner,
// so a scene smaller than a tile is never cut.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

#include "city/ground_builder.hpp"

namespace polis {
namespace {

using Clock = std::chrono::steady_clock;
using ClipperLib::cInt;

constexpr double kWorkTileM = 256.0;
// Scenes wider than this many work tiles get larger tiles, so that a stray coordinate cannot
// make the grid (or the draping cells inside a tile, at most 64 x 64) explode.
constexpr int64_t kMaxTilesPerAxis = 256;
constexpr double kMaxCellsPerTileAxis = 64.0;
// Two workers: the ground layers are built beside the buildings on a small machine.
constexpr unsigned kMaxWorkers = 2;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

template <typename Work>
void parallelFor(std::size_t count, Work&& work) {
  std::atomic<std::size_t> next{0};
  auto run = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < count;) work(i);
  };
  const unsigned workers = std::clamp(std::thread::hardware_concurrency(), 1u, kMaxWorkers);
  std::vector<std::thread> threads;
  for (unsigned i = 1; i < workers && count > 1; ++i) threads.emplace_back(run);
  run();
  for (auto& t : threads) t.join();
}

struct Surface {
  GroundLayer layer;
  GroundMaterial material;
  std::vector<clip::Paths> shapes;
  std::vector<clip::Box> boxes;
};

struct Piece {
  uint32_t surface;
  Triangulation triangulation;
};

struct TileResult {
  std::vector<Piece> pieces;
  std::vector<std::pair<uint32_t, std::pair<std::size_t, double>>> stats;  // polygons, m^2
  std::vector<std::string> failures;
};

struct TileGrid {
  cInt x0 = 0, y0 = 0, size = 1;
  int64_t nx = 0, ny = 0;
  int64_t clampX(cInt x) const { return std::clamp<int64_t>((x - x0) / size, 0, nx - 1); }
  int64_t clampY(cInt y) const { return std::clamp<int64_t>((y - y0) / size, 0, ny - 1); }
  clip::Box rect(int64_t tx, int64_t ty) const {
    // Outer tiles reach far beyond the data so that nothing is cut at the grid's edge.
    const cInt far = static_cast<cInt>(1) << 40;
    clip::Box b;
    b.min_x = tx == 0 ? x0 - far : x0 + tx * size;
    b.min_y = ty == 0 ? y0 - far : y0 + ty * size;
    b.max_x = tx == nx - 1 ? x0 + nx * size + far : x0 + (tx + 1) * size;
    b.max_y = ty == ny - 1 ? y0 + ny * size + far : y0 + (ty + 1) * size;
    return b;
  }
};

// One tile: union and clip each surface in draw order, road materials cut by earlier road
// materials, paths by roads and earlier paths; triangulated right here.
TileResult resolveTile(const GroundContext& ctx, const std::vector<Surface>& surfaces,
                       const std::vector<std::pair<uint32_t, uint32_t>>& members,
                       const clip::Box& rect, double drape_cell_m) {
  TileResult result;
  clip::Paths covered_roads, covered_paths;
  bool paths_started = false;
  std::size_t m = 0;
  while (m < members.size()) {
    const uint32_t s = members[m].first;
    clip::Paths subject;
    for (; m < members.size() && members[m].first == s; ++m) {
      const auto& shape = surfaces[s].shapes[members[m].second];
      subject.insert(subject.end(), shape.begin(), shape.end());
    }
    const GroundLayer layer = surfaces[s].layer;
    clip::Region region;
    if (layer == GroundLayer::Roads) {
      region = clip::subtractRegion(clip::clipToRect(subject, rect), covered_roads);
      covered_roads.insert(covered_roads.end(), region.paths.begin(), region.paths.end());
    } else if (layer == GroundLayer::Paths) {
      if (!paths_started) covered_paths = covered_roads;
      paths_started = true;
      region = clip::subtractRegion(clip::clipToRect(subject, rect), covered_paths);
      covered_paths.insert(covered_paths.end(), region.paths.begin(), region.paths.end());
    } else {
      region = clip::clipToRectRegion(subject, rect);
    }
    if (region.polygons.empty()) continue;
    result.stats.push_back({s, {region.polygons.size(), clip::area(region.paths)}});
    const auto polygons = ctx.builder.draped() ? clip::toPolygonsInCells(region.paths, drape_cell_m)
                                               : std::move(region.polygons);
    for (const Polygon& polygon : polygons) {
      Piece piece{s, {}};
      if (triangulatePolygon(polygon, piece.triangulation)) {
        result.pieces.push_back(std::move(piece));
      } else {
        result.failures.push_back(std::string("ground layer ") + groundLayerName(layer) + "/" +
                                  groundMaterialName(surfaces[s].material) + ": a polygon with " +
                                  std::to_string(polygon.outer.size()) +
                                  " outer points could not be triangulated; left out");
      }
    }
  }
  return result;
}

}  // namespace

std::pair<double, double> resolveSurfaces(GroundContext& ctx) {
  const auto start = Clock::now();
  // Flatten the inputs in draw order (the map is ordered by layer, then material).
  std::vector<Surface> surfaces;
  std::vector<std::pair<uint32_t, const SurfaceInput::Line*>> lines;
  for (auto& [key, input] : ctx.surfaces) {
    const auto index = static_cast<uint32_t>(surfaces.size());
    surfaces.push_back({key.first, key.second, std::move(input.shapes), {}});
    for (const auto& line : input.lines) lines.emplace_back(index, &line);
  }
  std::vector<clip::Paths> buffered(lines.size());
  parallelFor(lines.size(), [&](std::size_t i) {
    const auto& line = *lines[i].second;
    buffered[i] = clip::bufferLine(line.points, line.half_width_m, line.round_ends);
  });
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (!buffered[i].empty()) surfaces[lines[i].first].shapes.push_back(std::move(buffered[i]));
  }
  ctx.surfaces.clear();

  clip::Box all;
  for (auto& surface : surfaces) {
    surface.boxes.resize(surface.shapes.size());
    for (std::size_t i = 0; i < surface.shapes.size(); ++i) {
      surface.boxes[i].add(surface.shapes[i]);
      all.add(surface.boxes[i]);
    }
  }
  if (all.empty()) return {secondsSince(start), 0.0};
  TileGrid grid;
  const double extent = static_cast<double>(std::max(all.max_x - all.min_x, all.max_y - all.min_y));
  const double tile_m = std::max(kWorkTileM, extent / clip::kScale / kMaxTilesPerAxis);
  const double drape_cell_m = std::max(ctx.options.drape_cell_m, tile_m / kMaxCellsPerTileAxis);
  grid.size = static_cast<cInt>(tile_m * clip::kScale);
  grid.x0 = all.min_x;
  grid.y0 = all.min_y;
  grid.nx = (all.max_x - all.min_x) / grid.size + 1;
  grid.ny = (all.max_y - all.min_y) / grid.size + 1;

  // Members of each tile as (surface, shape), sorted by surface: the draw order.
  std::vector<std::vector<std::pair<uint32_t, uint32_t>>> tiles(grid.nx * grid.ny);
  for (uint32_t s = 0; s < surfaces.size(); ++s) {
    for (uint32_t i = 0; i < surfaces[s].boxes.size(); ++i) {
      const clip::Box& b = surfaces[s].boxes[i];
      if (b.empty()) continue;
      for (int64_t ty = grid.clampY(b.min_y); ty <= grid.clampY(b.max_y); ++ty) {
        for (int64_t tx = grid.clampX(b.min_x); tx <= grid.clampX(b.max_x); ++tx) {
          tiles[ty * grid.nx + tx].emplace_back(s, i);
        }
      }
    }
  }
  std::vector<TileResult> results(tiles.size());
  parallelFor(tiles.size(), [&](std::size_t t) {
    if (tiles[t].empty()) return;
    const auto tx = static_cast<int64_t>(t) % grid.nx, ty = static_cast<int64_t>(t) / grid.nx;
    results[t] = resolveTile(ctx, surfaces, tiles[t], grid.rect(tx, ty), drape_cell_m);
  });
  const double polygon_and_triangulation = secondsSince(start);

  // Serial, in tile order: the mesh does not depend on thread timing.
  std::vector<std::pair<std::size_t, std::size_t>> sizes(surfaces.size());
  for (const TileResult& r : results) {
    for (const Piece& piece : r.pieces) {
      sizes[piece.surface].first += piece.triangulation.points.size();
      sizes[piece.surface].second += piece.triangulation.triangles.size() * 3;
    }
  }
  for (std::size_t s = 0; s < surfaces.size(); ++s) {
    ctx.builder.reserve(surfaces[s].layer, surfaces[s].material, sizes[s].first, sizes[s].second);
  }
  for (TileResult& r : results) {
    for (const auto& [s, stat] : r.stats) {
      ctx.builder.addPolygonStats(surfaces[s].layer, surfaces[s].material, stat.first, stat.second);
    }
    for (const Piece& piece : r.pieces) {
      const Surface& s = surfaces[piece.surface];
      ctx.builder.addTriangulation(s.layer, s.material, piece.triangulation,
                                   groundLayerZ(s.layer, s.material));
    }
    for (const auto& failure : r.failures)
      ctx.diagnostics.warn("ground-geometry", "ground", failure);
    r = TileResult{};
  }
  return {polygon_and_triangulation, secondsSince(start) - polygon_and_triangulation};
}

}  // namespace polis
