// A tile filter (a bake's shard): the tiles it makes are the same bytes as without it, the
// others are not meshed, and what they would hold (tiles with geometry, exact bounds) comes
// from the bounds probe, which meshes few buildings and whose boxes hold every roof shape.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <glm/common.hpp>

#include "city/building_bounds.hpp"
#include "city/city_tiles.hpp"
#include "city/height_estimator.hpp"
#include "city/roof_inference.hpp"
#include "city/tile_file.hpp"

namespace polis {
namespace {

constexpr double kTileM = 100;
const char* const kShapes[] = {"flat",    "gabled", "hipped",  "half-hipped", "pyramidal",
                               "skillion", "gambrel", "mansard", "saltbox",     "dome",
                               "onion",    "round",  "cone"};

BuildingRecord building(int64_t id, double x, double y, double size, const char* roof,
                        std::optional<double> height) {
  BuildingRecord r;
  r.osm_id = id;
  r.building_type = "yes";
  r.roof_shape = roof;
  r.height_m = height;
  if (height) r.roof_height_m = *height * 0.4;
  r.polygons.push_back(
      {{{x, y}, {x + size, y}, {x + size, y + size * 0.6}, {x, y + size * 0.6}}, {}});
  return r;
}

// 3 x 3 tiles, 12 buildings each of every roof shape and size, some untagged (estimated).
std::vector<BuildingRecord> town() {
  std::vector<BuildingRecord> records;
  int64_t id = 1;
  for (int ty = 0; ty < 3; ++ty)
    for (int tx = 0; tx < 3; ++tx)
      for (int k = 0; k < 12; ++k) {
        const double x = tx * kTileM + 5 + (k % 4) * 23, y = ty * kTileM + 5 + (k / 4) * 30;
        const bool tagged = (k + tx) % 3 != 0;
        BuildingRecord r = building(id++, x, y, 8 + (k % 5) * 3, kShapes[(k + ty) % 13],
                                    tagged ? std::optional(5.0 + 3 * k + tx) : std::nullopt);
        if (k == 7) r.shop_kind = 1;
        records.push_back(std::move(r));
      }
  return records;
}

struct TiledRun {
  std::map<uint64_t, std::vector<uint8_t>> pieces;  // key -> the piece's canonical bytes
  TileFixUpStats stats;
  SkippedTiles skipped;
  CityMesh mesh;
};

std::vector<uint8_t> bytesOf(uint64_t key, const CityMesh& mesh) {
  return encodeTileFile({tileOfPieceKey(key), {{batchOfPieceKey(key), mesh}}});
}

TiledRun tiledRun(const TileFilter& filter) {
  std::vector<BuildingRecord> records = town();
  TiledCity tiled({kTileM, true, "town", filter});
  TileBucketer bucketer(kTileM, 5);
  std::vector<TileBatch> ready;
  bucketer.add(records, ready);
  bucketer.flushAll(ready);
  TiledRun run;
  for (TileBatch& b : ready) {
    const uint64_t key = tilePieceKey(b.tile, b.batch);
    const bool made = tiled.makes(b.tile);
    const CityMesh& mesh = tiled.generate(std::move(b), nullptr);
    if (made) run.pieces[key] = bytesOf(key, mesh);
  }
  estimateMissingHeights(records);
  inferMissingRoofShapes(records);
  const std::vector<double> bases(records.size(), 0.0);
  run.stats = tiled.finish(
      records, bases, [&](uint64_t key, const CityMesh& mesh) { run.pieces[key] = bytesOf(key, mesh); },
      [&](uint64_t key) { run.pieces.erase(key); });
  run.skipped = tiled.skippedTiles();
  Diagnostics diagnostics;
  CityBuildStats stats;
  run.mesh = tiled.takeMesh(stats, diagnostics);
  return run;
}

TEST(TileFilter, MadeTilesAreTheSameBytesAndTheOthersAreNotMeshed) {
  const TiledRun all = tiledRun({});
  const auto inside = [](glm::ivec2 t) { return (t.x + t.y) % 2 == 0; };
  const TiledRun part = tiledRun({inside, {}});
  std::size_t expected = 0;
  for (const auto& [key, bytes] : all.pieces) {
    if (!inside(tileOfPieceKey(key))) continue;
    ++expected;
    const auto it = part.pieces.find(key);
    ASSERT_NE(it, part.pieces.end()) << key;
    EXPECT_EQ(it->second, bytes) << key;
  }
  EXPECT_EQ(part.pieces.size(), expected);
  EXPECT_EQ(part.stats.tiles, 5u);
  EXPECT_EQ(part.stats.skipped, 4u);
  EXPECT_LT(part.stats.buildings_meshed, all.stats.buildings_meshed * 2 / 3);
  // The untagged buildings' estimates changed, so the fix-up had work in both runs.
  EXPECT_GT(all.stats.regenerated, 0u);

  // The unmade tiles as if made: which hold geometry, and their exact bounds.
  ASSERT_EQ(part.skipped.with_geometry.size(), 4u);
  for (const glm::ivec2 t : part.skipped.with_geometry) EXPECT_FALSE(inside(t));
  // Bounds over the unmade tiles' meshes, as the bake grows them.
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  Diagnostics scratch;
  std::vector<BuildingRecord> records = town();
  estimateMissingHeights(records);
  inferMissingRoofShapes(records);
  std::vector<BuildingRecord> outside;
  for (const BuildingRecord& r : records)
    if (!inside(tileOf(r, kTileM))) outside.push_back(r);
  const CityMesh other = buildCityOnBases(outside, std::vector<double>(outside.size(), 0.0), "", scratch);
  for (const CityVertex& v : other.vertices) lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
  for (const FacadeFrame& f : other.facades) {
    lo = glm::min(lo, glm::min(f.start_base, f.end_top));
    hi = glm::max(hi, glm::max(f.start_base, f.end_top));
  }
  ASSERT_TRUE(part.skipped.any_bounds);
  EXPECT_EQ(part.skipped.bounds_min, lo);
  EXPECT_EQ(part.skipped.bounds_max, hi);
  EXPECT_LT(part.skipped.buildings_probed, outside.size());
}

TEST(TileFilter, AlsoBuiltBuildingsReachTheCityMeshOnly) {
  const auto none = [](glm::ivec2) { return false; };
  const TiledRun run = tiledRun({none, [](const BuildingRecord& r) { return r.shop_kind != 0; }});
  EXPECT_TRUE(run.pieces.empty());
  ASSERT_EQ(run.mesh.buildings.size(), 9u);  // one shop per tile
  for (const BuildingDraw& d : run.mesh.buildings) EXPECT_EQ((d.osm_id - 1) % 12, 7);
  EXPECT_EQ(run.skipped.with_geometry.size(), 9u);
}

TEST(BuildingBoundsProbe, BoxesHoldEveryRoofShapeAndTheBoundsAreExact) {
  std::vector<BuildingRecord> records;
  int64_t id = 1;
  // Every shape, small and tall, wide and low, far from the origin, on sloping bases.
  for (int i = 0; i < 60; ++i)
    records.push_back(building(id++, 3000.0 + (i % 10) * 31.5, -1800.0 + (i / 10) * 27.25,
                               4 + (i % 7) * 5, kShapes[i % 13], 3.0 + (i * 7) % 40));
  records.push_back(building(id++, 10, 10, 5, "onion", std::nullopt));
  BuildingRecord broken = building(id++, 20, 20, 5, "flat", 5);
  broken.polygons[0].outer.resize(2);  // no usable polygon
  records.push_back(broken);
  std::vector<double> bases;
  std::vector<const BuildingRecord*> pointers;
  for (std::size_t i = 0; i < records.size(); ++i) {
    bases.push_back(std::sin(double(i)) * 12.0 + 2.0);  // on a slope about the origin's height
    pointers.push_back(&records[i]);
  }
  BuildingBoundsProbe probe(pointers, bases);
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (std::size_t i = 0; i < records.size(); ++i) {
    Diagnostics scratch;
    const CityMesh mesh = buildCityOnBases({records[i]}, std::span(bases).subspan(i, 1), "", scratch);
    const MeshBounds box = probe.box(i);
    for (const CityVertex& v : mesh.vertices) {
      EXPECT_TRUE(glm::all(glm::greaterThanEqual(v.position, box.min)) &&
                  glm::all(glm::lessThanEqual(v.position, box.max)))
          << "building " << records[i].osm_id << " roof " << records[i].roof_shape;
      lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
    }
    for (const FacadeFrame& f : mesh.facades) {
      for (const glm::vec3 corner : {f.start_base, f.end_top})
        EXPECT_TRUE(glm::all(glm::greaterThanEqual(corner, box.min)) &&
                    glm::all(glm::lessThanEqual(corner, box.max)))
            << "building " << records[i].osm_id << " wall";
      lo = glm::min(lo, glm::min(f.start_base, f.end_top));
      hi = glm::max(hi, glm::max(f.start_base, f.end_top));
    }
  }
  EXPECT_FALSE(probe.hasGeometry(records.size() - 1));
  const auto bounds = probe.bounds();
  ASSERT_TRUE(bounds);
  EXPECT_EQ(bounds->min, lo);
  EXPECT_EQ(bounds->max, hi);
  EXPECT_LT(probe.meshed(), records.size() / 2);

  const std::vector<const BuildingRecord*> only_broken{&records.back()};
  BuildingBoundsProbe nothing(only_broken, std::span(bases).last(1));
  EXPECT_FALSE(nothing.bounds());
}

}  // namespace
}  // namespace polis
