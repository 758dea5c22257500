// Terrain grid, chunks and building bases on synthetic height fields and on the real SRTM tile.
#include "city/terrain.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <map>
#include <random>

#include "../importers/dem_test_files.hpp"
#include "importers/footprint_geometry.hpp"
#include "../../support/time_limits.hpp"

namespace polis {
namespace {

const GeoPoint kMonaco{43.7384, 7.4246, 0.0};

double plane(double x, double y) { return 0.12 * x - 0.05 * y + 3.0; }

Polygon square(glm::dvec2 centre, double half) {
  return {{centre + glm::dvec2(-half, -half), centre + glm::dvec2(half, -half),
           centre + glm::dvec2(half, half), centre + glm::dvec2(-half, half)},
          {}};
}

// Checks every chunk: indices in range, triangles counter-clockwise from above, unit normals
// pointing up, terrain markers, bounds enclosing the vertices and inside the extent.
void checkChunks(const std::vector<TerrainChunk>& chunks, const Terrain& terrain) {
  const LocalBounds& extent = terrain.extent();
  for (const auto& chunk : chunks) {
    ASSERT_FALSE(chunk.vertices.empty());
    ASSERT_EQ(chunk.indices.size() % 3, 0u);
    for (uint32_t index : chunk.indices) ASSERT_LT(index, chunk.vertices.size());
    for (std::size_t t = 0; t < chunk.indices.size(); t += 3) {
      const glm::vec3 a = chunk.vertices[chunk.indices[t]].position;
      const glm::vec3 b = chunk.vertices[chunk.indices[t + 1]].position;
      const glm::vec3 c = chunk.vertices[chunk.indices[t + 2]].position;
      EXPECT_GT((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x), 0.0f);
    }
    for (const CityVertex& v : chunk.vertices) {
      EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
      EXPECT_GT(v.normal.z, 0.0f);
      EXPECT_EQ(v.building, kTerrainBuilding);
      EXPECT_EQ(v.facade_uv, glm::vec2(-1.0f));
      for (int k = 0; k < 3; ++k) {
        EXPECT_GE(v.position[k], chunk.bounds_min[k]);
        EXPECT_LE(v.position[k], chunk.bounds_max[k]);
        EXPECT_GE(v.colour[k], 0.0f);
        EXPECT_LE(v.colour[k], 1.0f);
      }
    }
    EXPECT_GE(chunk.bounds_min.x, extent.min.x - 1e-3);
    EXPECT_LE(chunk.bounds_max.x, extent.max.x + 1e-3);
    EXPECT_GE(chunk.bounds_min.y, extent.min.y - 1e-3);
    EXPECT_LE(chunk.bounds_max.y, extent.max.y + 1e-3);
    const double size = terrain.chunkSizeM();
    EXPECT_GE(chunk.bounds_min.x, chunk.tile.x * size - 1e-3);
    EXPECT_LE(chunk.bounds_max.x, (chunk.tile.x + 1) * size + 1e-3);
  }
}

TEST(Terrain, PlaneIsReproducedExactly) {
  const LocalBounds extent{{-300.5, -123.0}, {410.0, 290.25}};
  const Terrain terrain(plane, 30.0, extent);
  EXPECT_FALSE(terrain.isFlat());
  EXPECT_NEAR(terrain.spacingM(), 256.0 / 9, 1e-9);  // 30 m does not divide 256 m: 28.4 m
  const auto chunks = terrain.buildChunks();
  checkChunks(chunks, terrain);
  // Chunks align with multiples of 256 m: x tiles -2..1, y tiles -1..1.
  EXPECT_EQ(chunks.size(), 12u);
  const glm::vec3 up = glm::normalize(glm::vec3(-0.12f, 0.05f, 1.0f));
  for (const auto& chunk : chunks) {
    for (const CityVertex& v : chunk.vertices) {
      EXPECT_NEAR(v.position.z, plane(v.position.x, v.position.y), 1e-4);
      EXPECT_NEAR(glm::dot(v.normal, up), 1.0f, 1e-5f);
    }
  }
  EXPECT_NEAR(terrain.surfaceHeightAt(17.3, -40.1), plane(17.3, -40.1), 1e-4);
  // The lowest point of a plane under a square is one of its corners.
  EXPECT_NEAR(terrain.minHeightUnder(square({100, 50}, 12)), plane(88, 62), 1e-4);
}

TEST(Terrain, ChunksShareTheirBorderVertices) {
  auto hills = [](double x, double y) { return 20 * std::sin(x / 90) * std::cos(y / 70); };
  const Terrain terrain(hills, 20.0, LocalBounds{{-500, -500}, {500, 500}});
  const auto chunks = terrain.buildChunks();
  checkChunks(chunks, terrain);
  EXPECT_EQ(chunks.size(), 16u);  // tiles -2..1 in both directions
  // Every vertex position that appears in two chunks carries the same height and normal.
  std::map<std::pair<float, float>, CityVertex> seen;
  std::size_t shared = 0;
  for (const auto& chunk : chunks) {
    for (const CityVertex& v : chunk.vertices) {
      const auto [it, inserted] = seen.emplace(std::pair{v.position.x, v.position.y}, v);
      if (inserted) continue;
      ++shared;
      EXPECT_EQ(it->second.position.z, v.position.z);
      EXPECT_EQ(it->second.normal, v.normal);
    }
  }
  EXPECT_GT(shared, 100u);
}

TEST(Terrain, SubdivisionRefinesTheDemSpacing) {
  const LocalBounds extent{{0, 0}, {512, 512}};
  EXPECT_NEAR(Terrain(plane, 67.0, extent).spacingM(), 64.0, 1e-9);
  TerrainOptions options;
  options.subdivision = 4;
  EXPECT_NEAR(Terrain(plane, 67.0, extent, options).spacingM(), 16.0, 1e-9);
  options.spacing_m = 5;
  EXPECT_NEAR(Terrain(plane, 67.0, extent, options).spacingM(), 256.0 / 52, 1e-9);
  EXPECT_THROW(Terrain(plane, 67.0, LocalBounds{{0, 0}, {0, 10}}), std::invalid_argument);
}

TEST(Terrain, MinHeightUnderIsTheLowestPointOfTheDrawnSurface) {
  // A sharp valley along x = 10.3, between grid lines: the mesh cuts it off, and the base must
  // follow the mesh, not the deeper DEM.
  auto valley = [](double x, double y) { return std::abs(x - 10.3) + 0.02 * y; };
  const Terrain terrain(valley, 16.0, LocalBounds{{-200, -200}, {200, 200}});
  ASSERT_NEAR(terrain.spacingM(), 16.0, 1e-9);
  const Polygon footprint = square({12, 5}, 9);
  const double base = terrain.minHeightUnder(footprint);
  EXPECT_GT(base, valley(10.3, -4) + 1.0);  // the DEM's valley floor lies lower still
  // Brute force over the drawn surface: nothing lower, and the minimum is attained.
  std::mt19937 rng(3);
  auto check = [&](const Polygon& polygon) {
    const double lowest = terrain.minHeightUnder(polygon);
    glm::dvec2 lo = polygon.outer.front(), hi = lo;
    for (auto p : polygon.outer) lo = glm::min(lo, p), hi = glm::max(hi, p);
    double sampled = 1e9;
    std::uniform_real_distribution<double> ux(lo.x, hi.x), uy(lo.y, hi.y);
    for (int k = 0; k < 20000; ++k) {
      const glm::dvec2 p(ux(rng), uy(rng));
      if (!pointInRing(polygon.outer, p)) continue;
      const double h = terrain.surfaceHeightAt(p.x, p.y);
      EXPECT_GE(h, lowest - 1e-6);
      sampled = std::min(sampled, h);
    }
    EXPECT_NEAR(sampled, lowest, 0.05);
  };
  check(footprint);
  // A rotated L-shape over rolling hills.
  auto rolling = [](double x, double y) { return 8 * std::sin(x / 13 + 1) + 5 * std::cos(y / 9); };
  const Terrain hills(rolling, 10.0, LocalBounds{{-100, -100}, {100, 100}});
  Polygon l_shape{{{0, 0}, {30, 8}, {24, 30}, {14, 27}, {17, 16}, {-3, 10}}, {}};
  const double lowest = hills.minHeightUnder(l_shape);
  glm::dvec2 lo = l_shape.outer.front(), hi = lo;
  for (auto p : l_shape.outer) lo = glm::min(lo, p), hi = glm::max(hi, p);
  double sampled = 1e9;
  for (double x = lo.x; x <= hi.x; x += 0.1)
    for (double y = lo.y; y <= hi.y; y += 0.1)
      if (pointInRing(l_shape.outer, {x, y}))
        sampled = std::min(sampled, hills.surfaceHeightAt(x, y));
  EXPECT_LE(lowest, sampled + 1e-6);
  EXPECT_NEAR(sampled, lowest, 0.05);
}

TEST(Terrain, FlatGround) {
  const Terrain terrain = Terrain::flat(LocalBounds{{-100, -100}, {300, 120}});
  EXPECT_TRUE(terrain.isFlat());
  const auto chunks = terrain.buildChunks();
  checkChunks(chunks, terrain);
  EXPECT_EQ(chunks.size(), 6u);  // x tiles -1..1, y tiles -1..0
  for (const auto& chunk : chunks)
    for (const auto& v : chunk.vertices) {
      EXPECT_EQ(v.position.z, 0.0f);
      EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
    }
  EXPECT_EQ(terrain.minHeightUnder(square({0, 0}, 10)), 0.0);
  EXPECT_EQ(terrain.heightAt(55, 12), 0.0);
}

TEST(Terrain, DemMissingTheExtentGivesFlatGroundWithOneNotice) {
  const auto dir = test::scratchDir("terrain_flat");
  Diagnostics diagnostics;
  // A DEM around Aachen loaded for a scene at Monaco without an area: the terrain notices.
  const auto file = dir / "aachen.tif";
  ASSERT_TRUE(writeDem(
      file, test::lonLatGrid(6.0, 50.8, 0.001, 20, 20, [](double, double) { return 180.0; }),
      diagnostics));
  const DemMosaic far_away = loadDemMosaic({file}, kMonaco, diagnostics);
  ASSERT_EQ(far_away.rasterCount(), 1u);
  const LocalBounds extent{{-1000, -1000}, {1000, 1000}};
  const Terrain terrain(far_away, extent, diagnostics);
  EXPECT_TRUE(terrain.isFlat());
  EXPECT_EQ(diagnostics.count(), 1u);
  EXPECT_EQ(diagnostics.count("terrain-flat"), 1u);
  // No DEM at all (Aachen's scene): flat without a word.
  Diagnostics quiet;
  const DemMosaic none(kMonaco);
  EXPECT_TRUE(Terrain(none, extent, quiet).isFlat());
  EXPECT_EQ(quiet.count(), 0u);
  std::filesystem::remove_all(dir);
}

TEST(TerrainRealData, MonacoChunksAreQuickAndSane) {
  const auto file = test::dataFile("dem/N43E007.hgt");
  if (file.empty()) GTEST_SKIP() << "dem/N43E007.hgt not found (set POLIS_DATA)";
  const LocalBounds extent{{-1500, -1500}, {1500, 1500}};
  Diagnostics diagnostics;
  const auto start = std::chrono::steady_clock::now();
  DemLoadOptions load;
  load.area = extent;
  const DemMosaic dem = loadDemMosaic({file}, kMonaco, diagnostics, load);
  const auto loaded = std::chrono::steady_clock::now();
  TerrainOptions options;
  options.subdivision = 4;  // 16 m: the finer grid a viewer would draw
  const Terrain terrain(dem, extent, diagnostics, options);
  const auto chunks = terrain.buildChunks();
  const auto built = std::chrono::steady_clock::now();
  const double load_s = std::chrono::duration<double>(loaded - start).count();
  const double build_s = std::chrono::duration<double>(built - loaded).count();
  std::size_t vertices = 0, triangles = 0;
  float lowest = 1e9f, highest = -1e9f;
  for (const auto& chunk : chunks) {
    vertices += chunk.vertices.size();
    triangles += chunk.indices.size() / 3;
    lowest = std::min(lowest, chunk.bounds_min.z);
    highest = std::max(highest, chunk.bounds_max.z);
  }
  std::printf(
      "monaco 3 km terrain: load %.3f s, grid + %zu chunks %.3f s, %zu vertices, %zu "
      "triangles, spacing %.1f m, z %.1f .. %.1f m\n",
      load_s, chunks.size(), build_s, vertices, triangles, terrain.spacingM(), lowest, highest);
  EXPECT_FALSE(terrain.isFlat());
  EXPECT_LT(load_s + build_s, 1.0 * test::kTimeScale);
  EXPECT_NEAR(terrain.spacingM(), 16.0, 1e-9);
  EXPECT_EQ(chunks.size(), 144u);  // 12 × 12 tiles of 256 m
  checkChunks(chunks, terrain);
  // The sea lies below the origin, the hills north of it rise a few hundred metres.
  EXPECT_LT(lowest, -40.0f);
  EXPECT_GT(highest, 150.0f);
  EXPECT_LT(highest, 800.0f);
  // A 20 m building at the origin: its base is at or below the ground at its centre.
  const Polygon building = square({0, 0}, 10);
  EXPECT_LE(terrain.minHeightUnder(building), terrain.surfaceHeightAt(0, 0) + 1e-6);
  EXPECT_NEAR(terrain.surfaceHeightAt(0, 0), 0.0, 3.0);
}

}  // namespace
}  // namespace polis
