// Baked tile files (city/tile_file.hpp): every field survives encode -> decode, and every kind
// of damage (truncation, bad magic, flipped payload bits, another format version, indices
// beyond the vertices) is refused with a reason instead of crashing.
#include <gtest/gtest.h>

#include "city/tile_file.hpp"

namespace polis {
namespace {

CityMesh sampleMesh(float shift) {
  CityMesh m;
  for (int i = 0; i < 5; ++i)
    m.vertices.push_back({{shift + i, 2.5f * i, -1.0f}, {0, 0, 1}, {0.1f * i, 0.2f, 0.3f}, {-1, -1},
                          static_cast<uint32_t>(i % 2)});
  m.indices = {0, 1, 2, 2, 3, 4};
  m.buildings.push_back({-1234567890123ll, OsmType::Relation, true, 0, 3, {1, 2, 3}, {4, 5, 6}});
  m.buildings.push_back({42, OsmType::Way, false, 3, 3, {-1, -2, -3}, {7, 8, 9}});
  FacadeFrame f;
  f.start_base = {1.25f, 2.5f, 0.125f};
  f.end_top = {9.75f, 2.5f, 12.0f};
  f.origin = {1.25, 2.5000001, 0.125};
  f.direction = {1, 0};
  f.normal = {0, -1, 0};
  f.width_m = 8.5, f.height_m = 11.875, f.base_m = 0.5, f.building = 1, f.levels = 3.5f;
  f.wall_colour = {0.7f, 0.6f, 0.5f};
  f.grammar = 3;
  grammar::FacadeAttributes& a = f.attributes;
  a.width_m = 8.5f, a.height_m = 11.875f, a.levels = 3.5f, a.seed = 0xDEADBEEFu;
  a.entrance_count = 2, a.entrance_u = {1.5f, 6.0f, 0, 0}, a.entrance_main_mask = 2u;
  // Every wall attribute of the table at its largest value: the round trip covers new ones.
  for (uint32_t i = 0; i < grammar::kWallAttributeCount; ++i)
    grammar::setWallAttributeValue(a, i, grammar::kWallAttributes[i].values - 1);
  m.facades.push_back(f);
  m.bounds_min = {shift, 0, -1};
  m.bounds_max = {shift + 4, 10, 12};
  return m;
}

void expectMeshEq(const CityMesh& a, const CityMesh& b) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i) {
    EXPECT_EQ(a.vertices[i].position, b.vertices[i].position);
    EXPECT_EQ(a.vertices[i].normal, b.vertices[i].normal);
    EXPECT_EQ(a.vertices[i].colour, b.vertices[i].colour);
    EXPECT_EQ(a.vertices[i].facade_uv, b.vertices[i].facade_uv);
    EXPECT_EQ(a.vertices[i].building, b.vertices[i].building);
  }
  EXPECT_EQ(a.indices, b.indices);
  ASSERT_EQ(a.buildings.size(), b.buildings.size());
  for (std::size_t i = 0; i < a.buildings.size(); ++i) {
    const BuildingDraw &x = a.buildings[i], &y = b.buildings[i];
    EXPECT_EQ(x.osm_id, y.osm_id);
    EXPECT_EQ(x.osm_type, y.osm_type);
    EXPECT_EQ(x.is_part, y.is_part);
    EXPECT_EQ(x.first_index, y.first_index);
    EXPECT_EQ(x.index_count, y.index_count);
    EXPECT_EQ(x.bounds_min, y.bounds_min);
    EXPECT_EQ(x.bounds_max, y.bounds_max);
  }
  ASSERT_EQ(a.facades.size(), b.facades.size());
  for (std::size_t i = 0; i < a.facades.size(); ++i) {
    const FacadeFrame &x = a.facades[i], &y = b.facades[i];
    EXPECT_EQ(x.start_base, y.start_base);
    EXPECT_EQ(x.end_top, y.end_top);
    EXPECT_EQ(x.origin, y.origin);
    EXPECT_EQ(x.direction, y.direction);
    EXPECT_EQ(x.normal, y.normal);
    EXPECT_EQ(x.width_m, y.width_m);
    EXPECT_EQ(x.height_m, y.height_m);
    EXPECT_EQ(x.base_m, y.base_m);
    EXPECT_EQ(x.building, y.building);
    EXPECT_EQ(x.levels, y.levels);
    EXPECT_EQ(x.wall_colour, y.wall_colour);
    EXPECT_EQ(x.grammar, y.grammar);
    const auto &p = x.attributes, &q = y.attributes;
    EXPECT_EQ(p.width_m, q.width_m);
    EXPECT_EQ(p.height_m, q.height_m);
    EXPECT_EQ(p.levels, q.levels);
    EXPECT_EQ(p.seed, q.seed);
    EXPECT_EQ(p.building_class, q.building_class);
    EXPECT_EQ(p.shop_kind, q.shop_kind);
    EXPECT_EQ(p.material, q.material);
    EXPECT_EQ(p.entrance_count, q.entrance_count);
    EXPECT_EQ(p.entrance_u, q.entrance_u);
    EXPECT_EQ(p.entrance_main_mask, q.entrance_main_mask);
  }
  EXPECT_EQ(a.bounds_min, b.bounds_min);
  EXPECT_EQ(a.bounds_max, b.bounds_max);
}

TileContent sampleTile() {
  TileContent t;
  t.tile = {-3, 17};
  t.pieces.push_back({0, sampleMesh(0)});
  t.pieces.push_back({1, sampleMesh(100)});
  return t;
}

std::string decodeError(const std::vector<uint8_t>& bytes) {
  TileContent out;
  std::string error;
  EXPECT_FALSE(decodeTileFile(bytes, out, error));
  return error;
}

TEST(TileFile, TileRoundTripKeepsEveryField) {
  const TileContent tile = sampleTile();
  const std::vector<uint8_t> bytes = encodeTileFile(tile);
  ASSERT_GE(bytes.size(), kTileHeaderBytes);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(bytes.data()), 8), "POLISTIL");
  TileContent back;
  std::string error;
  ASSERT_TRUE(decodeTileFile(bytes, back, error)) << error;
  EXPECT_EQ(back.tile, tile.tile);
  ASSERT_EQ(back.pieces.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.pieces[i].batch, tile.pieces[i].batch);
    expectMeshEq(back.pieces[i].mesh, tile.pieces[i].mesh);
  }
  // The same content always gives the same bytes (bakes on two machines agree).
  EXPECT_EQ(encodeTileFile(back), bytes);
}

TEST(TileFile, HeaderIsLittleEndianWithVersionAndChecksum) {
  const std::vector<uint8_t> bytes = encodeTileFile(sampleTile());
  EXPECT_EQ(bytes[8], kTileFormatVersion & 0xFF);
  EXPECT_EQ(bytes[9], 0);
  EXPECT_EQ(bytes[12], 1);  // kind: tile
  uint64_t size = 0;
  for (int i = 0; i < 8; ++i) size |= uint64_t{bytes[16 + i]} << (8 * i);
  EXPECT_EQ(size, bytes.size() - kTileHeaderBytes);
  uint32_t crc = 0;
  for (int i = 0; i < 4; ++i) crc |= uint32_t{bytes[24 + i]} << (8 * i);
  EXPECT_EQ(crc, crc32(std::span(bytes).subspan(kTileHeaderBytes)));
  const uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc32(check), 0xCBF43926u);  // the CRC-32 check value
}

TEST(TileFile, TruncatedFilesAreRefused) {
  const std::vector<uint8_t> bytes = encodeTileFile(sampleTile());
  for (std::size_t keep : {std::size_t{0}, std::size_t{7}, kTileHeaderBytes - 1, kTileHeaderBytes,
                           bytes.size() / 2, bytes.size() - 1}) {
    const std::string error = decodeError({bytes.begin(), bytes.begin() + static_cast<long>(keep)});
    EXPECT_NE(error.find("truncated"), std::string::npos) << keep << ": " << error;
  }
}

TEST(TileFile, BadMagicVersionKindAndChecksumAreRefused) {
  const std::vector<uint8_t> good = encodeTileFile(sampleTile());
  auto magic = good;
  magic[0] = 'X';
  EXPECT_NE(decodeError(magic).find("bad magic"), std::string::npos);
  auto version = good;
  version[8] = static_cast<uint8_t>(kTileFormatVersion + 1);
  EXPECT_NE(decodeError(version).find("format version " + std::to_string(kTileFormatVersion + 1)), std::string::npos);
  auto flipped = good;
  flipped[good.size() - 3] ^= 0x10;
  EXPECT_NE(decodeError(flipped).find("checksum mismatch"), std::string::npos);
  TileContent tile;
  std::string error;
  BaseContent base;
  EXPECT_FALSE(decodeBaseFile(good, base, error));
  EXPECT_NE(error.find("a tile file where a base file was expected"), std::string::npos) << error;
}

TEST(TileFile, InconsistentPayloadsAreRefusedEvenWithAGoodChecksum) {
  TileContent bad_index = sampleTile();
  bad_index.pieces[1].mesh.indices[4] = 99;
  EXPECT_NE(decodeError(encodeTileFile(bad_index)).find("index 99 beyond 5 vertices"), std::string::npos);
  TileContent bad_range = sampleTile();
  bad_range.pieces[0].mesh.buildings[1].index_count = 1000;
  EXPECT_NE(decodeError(encodeTileFile(bad_range)).find("building 42"), std::string::npos);
  TileContent bad_class = sampleTile();
  bad_class.pieces[0].mesh.facades[0].attributes.building_class = static_cast<grammar::BuildingClass>(77);
  EXPECT_NE(decodeError(encodeTileFile(bad_class)).find("class 77"), std::string::npos);
}

TEST(TileFile, BaseRoundTripKeepsEveryField) {
  BaseContent base;
  TerrainChunk chunk;
  chunk.tile = {2, -1};
  chunk.vertices = sampleMesh(3).vertices;
  chunk.indices = {0, 1, 2};
  chunk.bounds_min = {0, 0, -2}, chunk.bounds_max = {5, 5, 8};
  base.terrain = {chunk, chunk};
  base.ground.vertices = sampleMesh(7).vertices;
  base.ground.indices = {2, 3, 4, 0, 1, 2};
  base.ground.draws.push_back({GroundLayer::Roads, GroundMaterial::Grass, 0, 6, 2, 123.5});
  base.ground.bounds_min = {-1, -1, 0}, base.ground.bounds_max = {9, 9, 0.05f};
  base.trees.push_back({{1, 2, 3}, 12.5f, 0.8f, 1.25f, TreeModel::Pine});
  base.furniture.push_back({{4, 5, 6}, 3.5f, -0.5f, FurnitureKind::Bench});
  base.tree_models.assign(kTreeModelCount, BakedModel{sampleMesh(1).vertices, {0, 1, 2}, false});
  base.furniture_models.assign(kFurnitureKindCount, BakedModel{sampleMesh(2).vertices, {2, 1, 0}, true});
  LightSource light;
  light.position = {1, 2, 5}, light.colour = {1, 0.8f, 0.6f}, light.intensity = 40;
  light.range_m = 18, light.direction = {0, 0.5f, -0.8f}, light.spot_outer_deg = 60;
  light.spot_inner_deg = 30, light.kind = LightKind::ShopFront, light.hours = 0, light.min_night = 0.2f;
  light.glow_radius_m = 0.18f;
  base.lights.lights = {light};
  base.lights.hours = {defaultShopHours()};
  const std::vector<uint8_t> bytes = encodeBaseFile(base);
  BaseContent back;
  std::string error;
  ASSERT_TRUE(decodeBaseFile(bytes, back, error)) << error;
  EXPECT_EQ(encodeBaseFile(back), bytes);
  ASSERT_EQ(back.terrain.size(), 2u);
  EXPECT_EQ(back.terrain[1].tile, chunk.tile);
  EXPECT_EQ(back.terrain[1].indices, chunk.indices);
  EXPECT_EQ(back.terrain[1].bounds_max, chunk.bounds_max);
  EXPECT_EQ(back.ground.indices, base.ground.indices);
  ASSERT_EQ(back.ground.draws.size(), 1u);
  EXPECT_EQ(back.ground.draws[0].layer, GroundLayer::Roads);
  EXPECT_EQ(back.ground.draws[0].area_m2, 123.5);
  ASSERT_EQ(back.trees.size(), 1u);
  EXPECT_EQ(back.trees[0].model, TreeModel::Pine);
  EXPECT_EQ(back.trees[0].crown_scale, 0.8f);
  EXPECT_EQ(back.furniture[0].kind, FurnitureKind::Bench);
  EXPECT_TRUE(back.furniture_models[3].from_file);
  ASSERT_EQ(back.lights.lights.size(), 1u);
  EXPECT_EQ(back.lights.lights[0].kind, LightKind::ShopFront);
  EXPECT_EQ(back.lights.lights[0].spot_inner_deg, 30);
  EXPECT_EQ(back.lights.lights[0].glow_radius_m, 0.18f);
  EXPECT_EQ(back.lights.hours, base.lights.hours);
  base.lights.lights[0].hours = 5;  // names a schedule that is not there
  EXPECT_FALSE(decodeBaseFile(encodeBaseFile(base), back, error));
  EXPECT_NE(error.find("schedule 5 of 1"), std::string::npos) << error;
}

}  // namespace
}  // namespace polis
