#include "city/tile_file.hpp"

#include <array>
#include <cstdio>
#include <cstring>

#include "city/byte_stream.hpp"

namespace polis {
namespace {

// Sizes on file, for bounding counts before anything is allocated.
constexpr uint64_t kVertexBytes = 12 * 4 + 4;
constexpr uint64_t kBuildingBytes = 8 + 4 + 4 + 4 + 24;
constexpr uint64_t kFacadeBytes = 12 + 12 + 24 + 16 + 12 + 24 + 4 + 4 + 12 + 4 + 9 * 4 + 4 * 4;
constexpr uint64_t kDrawBytes = 4 + 4 + 4 + 4 + 8;
constexpr uint64_t kTreeBytes = 12 + 12 + 1;
constexpr uint64_t kFurnitureBytes = 12 + 8 + 1;
constexpr uint64_t kLightBytes = 3 * 12 + 4 * 4 + 1 + 4 + 4 + 4;
constexpr uint64_t kHoursBytes = 7 * (1 + 4 * kMaxOpeningSpansPerDay);

std::string format(const char* fmt, auto... args) {
  char text[256];
  std::snprintf(text, sizeof text, fmt, args...);
  return text;
}

void writeVertices(ByteWriter& w, const std::vector<CityVertex>& vertices) {
  w.u32(static_cast<uint32_t>(vertices.size()));
  for (const CityVertex& v : vertices) {
    w.vec3(v.position), w.vec3(v.normal), w.vec3(v.colour), w.vec2(v.facade_uv);
    w.u32(v.building);
  }
}

void writeIndices(ByteWriter& w, const std::vector<uint32_t>& indices) {
  w.u32(static_cast<uint32_t>(indices.size()));
  for (uint32_t i : indices) w.u32(i);
}

bool readVertices(ByteReader& r, std::vector<CityVertex>& vertices) {
  const uint32_t n = r.u32();
  if (!r.canRead(n, kVertexBytes)) return false;
  vertices.resize(n);
  for (CityVertex& v : vertices) {
    v.position = r.vec3(), v.normal = r.vec3(), v.colour = r.vec3(), v.facade_uv = r.vec2();
    v.building = r.u32();
  }
  return !r.failed();
}

// Indices must name vertices of the same mesh: a flipped bit would otherwise read past the
// vertex buffer on the GPU.
bool readIndices(ByteReader& r, std::vector<uint32_t>& indices, std::size_t vertex_count,
                 std::string& error) {
  const uint32_t n = r.u32();
  if (!r.canRead(n, 4)) return false;
  indices.resize(n);
  for (uint32_t& i : indices) {
    i = r.u32();
    if (i >= vertex_count) {
      error = format("index %u beyond %zu vertices", i, vertex_count);
      return false;
    }
  }
  return true;
}

void writeFacade(ByteWriter& w, const FacadeFrame& f) {
  w.vec3(f.start_base), w.vec3(f.end_top), w.dvec3(f.origin), w.dvec2(f.direction);
  w.vec3(f.normal), w.f64(f.width_m), w.f64(f.height_m), w.f64(f.base_m);
  w.u32(f.building), w.f32(f.levels), w.vec3(f.wall_colour), w.u32(f.grammar);
  const grammar::FacadeAttributes& a = f.attributes;
  w.f32(a.width_m), w.f32(a.height_m), w.f32(a.levels), w.u32(a.seed);
  for (uint32_t i = 0; i < grammar::kWallAttributeCount; ++i) w.u32(grammar::wallAttributeValue(a, i));
  w.u32(a.entrance_count);
  for (float u : a.entrance_u) w.f32(u);
  w.u32(a.entrance_main_mask);
}

bool readFacade(ByteReader& r, FacadeFrame& f, std::string& error) {
  f.start_base = r.vec3(), f.end_top = r.vec3(), f.origin = r.dvec3(), f.direction = r.dvec2();
  f.normal = r.vec3(), f.width_m = r.f64(), f.height_m = r.f64(), f.base_m = r.f64();
  f.building = r.u32(), f.levels = r.f32(), f.wall_colour = r.vec3(), f.grammar = r.u32();
  grammar::FacadeAttributes& a = f.attributes;
  a.width_m = r.f32(), a.height_m = r.f32(), a.levels = r.f32(), a.seed = r.u32();
  std::array<uint32_t, grammar::kWallAttributeCount> values{};
  for (uint32_t& v : values) v = r.u32();
  a.entrance_count = r.u32();
  for (float& u : a.entrance_u) u = r.f32();
  a.entrance_main_mask = r.u32();
  for (uint32_t i = 0; i < grammar::kWallAttributeCount; ++i) {
    if (!grammar::wallAttributeValueValid(i, values[i])) {
      error = format("facade with %s %u", std::string(grammar::kWallAttributes[i].what).c_str(),
                     values[i]);
      return false;
    }
    grammar::setWallAttributeValue(a, i, values[i]);
  }
  if (a.entrance_count > grammar::kMaxEntrancesPerFacade) {
    error = format("facade with %u entrances", a.entrance_count);
    return false;
  }
  return true;
}

void writeMesh(ByteWriter& w, const CityMesh& mesh) {
  w.vec3(mesh.bounds_min), w.vec3(mesh.bounds_max);
  writeVertices(w, mesh.vertices);
  writeIndices(w, mesh.indices);
  w.u32(static_cast<uint32_t>(mesh.buildings.size()));
  for (const BuildingDraw& b : mesh.buildings) {
    w.i64(b.osm_id), w.u8(static_cast<uint8_t>(b.osm_type)), w.u8(b.is_part ? 1 : 0), w.u16(0);
    w.u32(b.first_index), w.u32(b.index_count), w.vec3(b.bounds_min), w.vec3(b.bounds_max);
  }
  w.u32(static_cast<uint32_t>(mesh.facades.size()));
  for (const FacadeFrame& f : mesh.facades) writeFacade(w, f);
}

bool readMesh(ByteReader& r, CityMesh& mesh, std::string& error) {
  mesh.bounds_min = r.vec3(), mesh.bounds_max = r.vec3();
  if (!readVertices(r, mesh.vertices) || !readIndices(r, mesh.indices, mesh.vertices.size(), error))
    return false;
  const uint32_t buildings = r.u32();
  if (!r.canRead(buildings, kBuildingBytes)) return false;
  mesh.buildings.resize(buildings);
  for (BuildingDraw& b : mesh.buildings) {
    b.osm_id = r.i64();
    const uint8_t type = r.u8();
    b.is_part = r.u8() != 0;
    r.u16();
    b.first_index = r.u32(), b.index_count = r.u32();
    b.bounds_min = r.vec3(), b.bounds_max = r.vec3();
    if (type > static_cast<uint8_t>(OsmType::Relation) ||
        uint64_t{b.first_index} + b.index_count > mesh.indices.size()) {
      error = format("building %lld with type %u, indices %u+%u of %zu",
                     static_cast<long long>(b.osm_id), type, b.first_index, b.index_count,
                     mesh.indices.size());
      return false;
    }
    b.osm_type = static_cast<OsmType>(type);
  }
  const uint32_t facades = r.u32();
  if (!r.canRead(facades, kFacadeBytes)) return false;
  mesh.facades.resize(facades);
  for (FacadeFrame& f : mesh.facades)
    if (!readFacade(r, f, error)) return false;
  return !r.failed();
}

void writeModel(ByteWriter& w, const BakedModel& m) {
  writeVertices(w, m.vertices);
  writeIndices(w, m.indices);
  w.u8(m.from_file ? 1 : 0);
}

bool readModel(ByteReader& r, BakedModel& m, std::string& error) {
  if (!readVertices(r, m.vertices) || !readIndices(r, m.indices, m.vertices.size(), error))
    return false;
  m.from_file = r.u8() != 0;
  return !r.failed();
}

std::vector<uint8_t> withHeader(TileFileKind kind, std::vector<uint8_t> payload) {
  std::vector<uint8_t> file;
  file.reserve(kTileHeaderBytes + payload.size());
  ByteWriter w(file);
  for (char c : kTileFileMagic) w.u8(static_cast<uint8_t>(c));
  w.u32(kTileFormatVersion), w.u32(static_cast<uint32_t>(kind));
  w.u64(payload.size()), w.u32(crc32(payload)), w.u32(0);
  file.insert(file.end(), payload.begin(), payload.end());
  return file;
}

// The payload of a well-formed file of `kind`, or an empty span with `error` set.
bool checkHeader(std::span<const uint8_t> bytes, TileFileKind kind,
                 std::span<const uint8_t>& payload, std::string& error) {
  if (bytes.size() < kTileHeaderBytes) {
    error = format("truncated: %zu bytes, the header alone takes %zu", bytes.size(), kTileHeaderBytes);
    return false;
  }
  if (std::memcmp(bytes.data(), kTileFileMagic, sizeof kTileFileMagic) != 0) {
    error = "bad magic: not a polis tile file";
    return false;
  }
  ByteReader r(bytes.subspan(sizeof kTileFileMagic));
  const uint32_t version = r.u32(), file_kind = r.u32();
  const uint64_t size = r.u64();
  const uint32_t stored_crc = r.u32();
  if (version != kTileFormatVersion) {
    error = format("format version %u, this build reads version %u (rebake)", version,
                   kTileFormatVersion);
    return false;
  }
  if (file_kind != static_cast<uint32_t>(kind)) {
    error = format("a %s file where a %s file was expected", file_kind == 2 ? "base" : "tile",
                   kind == TileFileKind::Base ? "base" : "tile");
    return false;
  }
  if (bytes.size() - kTileHeaderBytes != size) {
    error = format("truncated: payload of %llu bytes announced, %zu present",
                   static_cast<unsigned long long>(size), bytes.size() - kTileHeaderBytes);
    return false;
  }
  payload = bytes.subspan(kTileHeaderBytes);
  const uint32_t crc = crc32(payload);
  if (crc != stored_crc) {
    error = format("checksum mismatch: stored %08x, computed %08x", stored_crc, crc);
    return false;
  }
  return true;
}

bool payloadError(const ByteReader& r, std::string& error) {
  if (error.empty()) error = r.failed() ? "counts exceed the payload" : "trailing bytes";
  error = format("payload at byte %zu: ", r.position()) + error;
  return false;
}

}  // namespace

uint32_t crc32(std::span<const uint8_t> bytes, uint32_t crc) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (uint8_t b : bytes) crc = table[(crc ^ b) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

uint64_t pieceGpuBytes(const CityMesh& mesh) {
  // 80 bytes: FacadeInstance in shaders/shared/facade_layout.h.
  return mesh.vertices.size() * sizeof(CityVertex) + mesh.indices.size() * 4 +
         mesh.facades.size() * 80;
}

std::vector<uint8_t> encodeTileFile(const TileContent& tile) {
  std::vector<uint8_t> payload;
  ByteWriter w(payload);
  w.i32(tile.tile.x), w.i32(tile.tile.y), w.u32(static_cast<uint32_t>(tile.pieces.size()));
  for (const TilePiece& piece : tile.pieces) {
    w.u32(piece.batch);
    writeMesh(w, piece.mesh);
  }
  return withHeader(TileFileKind::Tile, std::move(payload));
}

bool decodeTileFile(std::span<const uint8_t> bytes, TileContent& out, std::string& error) {
  std::span<const uint8_t> payload;
  if (!checkHeader(bytes, TileFileKind::Tile, payload, error)) return false;
  ByteReader r(payload);
  out.tile.x = r.i32(), out.tile.y = r.i32();
  const uint32_t pieces = r.u32();
  if (!r.canRead(pieces, 4)) return payloadError(r, error);
  out.pieces.resize(pieces);
  for (TilePiece& piece : out.pieces) {
    piece.batch = r.u32();
    if (!readMesh(r, piece.mesh, error)) return payloadError(r, error);
  }
  if (r.remaining() != 0) return payloadError(r, error);
  return true;
}

std::vector<uint8_t> encodeBaseFile(const BaseContent& base) {
  std::vector<uint8_t> payload;
  ByteWriter w(payload);
  w.u32(static_cast<uint32_t>(base.terrain.size()));
  for (const TerrainChunk& c : base.terrain) {
    w.i32(c.tile.x), w.i32(c.tile.y), w.vec3(c.bounds_min), w.vec3(c.bounds_max);
    writeVertices(w, c.vertices);
    writeIndices(w, c.indices);
  }
  const GroundMesh& g = base.ground;
  w.vec3(g.bounds_min), w.vec3(g.bounds_max);
  writeVertices(w, g.vertices);
  writeIndices(w, g.indices);
  w.u32(static_cast<uint32_t>(g.draws.size()));
  for (const GroundDraw& d : g.draws) {
    w.u8(static_cast<uint8_t>(d.layer)), w.u8(static_cast<uint8_t>(d.material)), w.u16(0);
    w.u32(d.first_index), w.u32(d.index_count), w.u32(d.polygon_count), w.f64(d.area_m2);
  }
  w.u32(static_cast<uint32_t>(base.trees.size()));
  for (const TreeInstance& t : base.trees) {
    w.vec3(t.position), w.f32(t.height_m), w.f32(t.crown_scale), w.f32(t.rotation_rad);
    w.u8(static_cast<uint8_t>(t.model));
  }
  w.u32(static_cast<uint32_t>(base.furniture.size()));
  for (const FurnitureInstance& f : base.furniture) {
    w.vec3(f.position), w.f32(f.height_m), w.f32(f.rotation_rad), w.u8(static_cast<uint8_t>(f.kind));
  }
  w.u32(static_cast<uint32_t>(base.tree_models.size()));
  for (const BakedModel& m : base.tree_models) writeModel(w, m);
  w.u32(static_cast<uint32_t>(base.furniture_models.size()));
  for (const BakedModel& m : base.furniture_models) writeModel(w, m);
  w.u32(static_cast<uint32_t>(base.lights.lights.size()));
  for (const LightSource& l : base.lights.lights) {
    w.vec3(l.position), w.vec3(l.colour), w.f32(l.intensity), w.f32(l.range_m);
    w.vec3(l.direction), w.f32(l.spot_outer_deg), w.f32(l.spot_inner_deg);
    w.u8(static_cast<uint8_t>(l.kind)), w.i32(l.hours), w.f32(l.min_night), w.f32(l.glow_radius_m);
  }
  w.u32(static_cast<uint32_t>(base.lights.hours.size()));
  for (const OpeningHours& h : base.lights.hours)
    for (const OpeningHours::Day& d : h.days) {
      w.u8(d.count);
      for (const OpeningHours::Span& s : d.spans) w.u16(s.start_min), w.u16(s.end_min);
    }
  return withHeader(TileFileKind::Base, std::move(payload));
}

bool decodeBaseFile(std::span<const uint8_t> bytes, BaseContent& out, std::string& error) {
  std::span<const uint8_t> payload;
  if (!checkHeader(bytes, TileFileKind::Base, payload, error)) return false;
  ByteReader r(payload);
  const uint32_t chunks = r.u32();
  if (!r.canRead(chunks, 8 + 24 + 8)) return payloadError(r, error);
  out.terrain.resize(chunks);
  for (TerrainChunk& c : out.terrain) {
    c.tile.x = r.i32(), c.tile.y = r.i32(), c.bounds_min = r.vec3(), c.bounds_max = r.vec3();
    if (!readVertices(r, c.vertices) || !readIndices(r, c.indices, c.vertices.size(), error))
      return payloadError(r, error);
  }
  GroundMesh& g = out.ground;
  g.bounds_min = r.vec3(), g.bounds_max = r.vec3();
  if (!readVertices(r, g.vertices) || !readIndices(r, g.indices, g.vertices.size(), error))
    return payloadError(r, error);
  const uint32_t draws = r.u32();
  if (!r.canRead(draws, kDrawBytes)) return payloadError(r, error);
  g.draws.resize(draws);
  for (GroundDraw& d : g.draws) {
    const uint8_t layer = r.u8(), material = r.u8();
    r.u16();
    d.first_index = r.u32(), d.index_count = r.u32(), d.polygon_count = r.u32(), d.area_m2 = r.f64();
    if (layer > static_cast<uint8_t>(GroundLayer::Structures) || material >= kGroundMaterialCount ||
        uint64_t{d.first_index} + d.index_count > g.indices.size()) {
      error = format("ground draw with layer %u, material %u, indices %u+%u", layer, material,
                     d.first_index, d.index_count);
      return payloadError(r, error);
    }
    d.layer = static_cast<GroundLayer>(layer);
    d.material = static_cast<GroundMaterial>(material);
  }
  const uint32_t trees = r.u32();
  if (!r.canRead(trees, kTreeBytes)) return payloadError(r, error);
  out.trees.resize(trees);
  for (TreeInstance& t : out.trees) {
    t.position = r.vec3(), t.height_m = r.f32(), t.crown_scale = r.f32(), t.rotation_rad = r.f32();
    const uint8_t model = r.u8();
    if (model >= kTreeModelCount) {
      error = format("tree model %u", model);
      return payloadError(r, error);
    }
    t.model = static_cast<TreeModel>(model);
  }
  const uint32_t furniture = r.u32();
  if (!r.canRead(furniture, kFurnitureBytes)) return payloadError(r, error);
  out.furniture.resize(furniture);
  for (FurnitureInstance& f : out.furniture) {
    f.position = r.vec3(), f.height_m = r.f32(), f.rotation_rad = r.f32();
    const uint8_t kind = r.u8();
    if (kind >= kFurnitureKindCount) {
      error = format("furniture kind %u", kind);
      return payloadError(r, error);
    }
    f.kind = static_cast<FurnitureKind>(kind);
  }
  for (auto [models, expected] : {std::pair{&out.tree_models, kTreeModelCount},
                                  std::pair{&out.furniture_models, std::size_t{kFurnitureKindCount}}}) {
    const uint32_t n = r.u32();
    if (n != expected) {
      error = r.failed() ? "" : format("%u models where this build has %zu kinds", n, expected);
      return payloadError(r, error);
    }
    models->resize(n);
    for (BakedModel& m : *models)
      if (!readModel(r, m, error)) return payloadError(r, error);
  }
  const uint32_t lights = r.u32();
  if (!r.canRead(lights, kLightBytes)) return payloadError(r, error);
  out.lights.lights.resize(lights);
  for (LightSource& l : out.lights.lights) {
    l.position = r.vec3(), l.colour = r.vec3(), l.intensity = r.f32(), l.range_m = r.f32();
    l.direction = r.vec3(), l.spot_outer_deg = r.f32(), l.spot_inner_deg = r.f32();
    const uint8_t kind = r.u8();
    l.hours = r.i32(), l.min_night = r.f32(), l.glow_radius_m = r.f32();
    if (kind >= kLightKindCount) {
      error = format("light kind %u", kind);
      return payloadError(r, error);
    }
    l.kind = static_cast<LightKind>(kind);
  }
  const uint32_t hours = r.u32();
  if (!r.canRead(hours, kHoursBytes)) return payloadError(r, error);
  out.lights.hours.resize(hours);
  for (OpeningHours& h : out.lights.hours)
    for (OpeningHours::Day& d : h.days) {
      d.count = r.u8();
      for (OpeningHours::Span& s : d.spans) s.start_min = r.u16(), s.end_min = r.u16();
      if (d.count > kMaxOpeningSpansPerDay) {
        error = format("opening hours with %u spans a day", d.count);
        return payloadError(r, error);
      }
    }
  for (const LightSource& l : out.lights.lights)
    if (l.hours >= static_cast<int32_t>(hours)) {
      error = format("light names schedule %d of %u", l.hours, hours);
      return payloadError(r, error);
    }
  if (r.failed() || r.remaining() != 0) return payloadError(r, error);
  return true;
}

}  // namespace polis
