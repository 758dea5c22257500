#pragma once
// Baked city files (`polis bake`, docs/tile-format.md): one file per tile holding the tile's
// building pieces exactly as the generator made them, and one base file holding what is drawn
// city-wide (terrain chunks, ground layers, tree and furniture instances with their models,
// local lights). Every file is a 32-byte header (magic, format version, kind, payload size,
// CRC-32 of the payload) and a little-endian payload. Decoding never throws and never reads
// past the bytes it is given: a bad file comes back as a one-line reason.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "city/city_mesh.hpp"
#include "city/ground_layers.hpp"
#include "city/light_sources.hpp"
#include "city/street_furniture.hpp"
#include "city/terrain.hpp"
#include "city/vegetation.hpp"

namespace polis {

inline constexpr char kTileFileMagic[8] = {'P', 'O', 'L', 'I', 'S', 'T', 'I', 'L'};
// Bumped whenever the payload layout changes; readers accept only their own version. Every
// wall attribute of grammar/wall_attribute_table.hpp is a field of each facade record, so a
// table with more of them than the first three is another layout: each one more adds 16 (the
// layout version below stays under 16).
inline constexpr uint32_t kTileLayoutVersion = 2;  // 2: lights carry their glow radius
inline constexpr uint32_t kTileFormatVersion =
    kTileLayoutVersion + 16 * (grammar::kWallAttributeCount - 3);
static_assert(kTileLayoutVersion < 16);
inline constexpr std::size_t kTileHeaderBytes = 32;

enum class TileFileKind : uint32_t { Tile = 1, Base = 2 };

// One keyed piece of a tile (setCityPiece, scene/city_inputs.hpp): the batch number within the tile and
// its mesh, indices local to the piece.
struct TilePiece {
  uint32_t batch = 0;
  CityMesh mesh;
};

struct TileContent {
  glm::ivec2 tile{0};
  std::vector<TilePiece> pieces;  // batch order
};

// Instanced models as loaded for the city (scene/tree_models, scene/furniture_models), by kind.
struct BakedModel {
  std::vector<CityVertex> vertices;
  std::vector<uint32_t> indices;
  bool from_file = false;  // furniture: the catalogue's glTF (false: the built-in mesh)
};

struct BaseContent {
  std::vector<TerrainChunk> terrain;  // empty: flat ground
  GroundMesh ground;                  // vertices, indices, draws and bounds (no stats)
  std::vector<TreeInstance> trees;
  std::vector<FurnitureInstance> furniture;
  std::vector<BakedModel> tree_models;       // kTreeModelCount entries
  std::vector<BakedModel> furniture_models;  // kFurnitureKindCount entries
  LightSet lights;
};

// Header + payload, ready to write.
std::vector<uint8_t> encodeTileFile(const TileContent& tile);
std::vector<uint8_t> encodeBaseFile(const BaseContent& base);

// Reads a whole file's bytes; false with `error` set ("bad magic ...", "truncated ...",
// "checksum mismatch ...", "format version N, this build reads M", "payload: ...").
bool decodeTileFile(std::span<const uint8_t> bytes, TileContent& out, std::string& error);
bool decodeBaseFile(std::span<const uint8_t> bytes, BaseContent& out, std::string& error);

// CRC-32 (IEEE 802.3, reflected, as zlib's crc32), continued from `crc`.
uint32_t crc32(std::span<const uint8_t> bytes, uint32_t crc = 0);

// GPU bytes a piece takes once uploaded (vertices, indices, facade instances), the figure the
// tile loader budgets with.
uint64_t pieceGpuBytes(const CityMesh& mesh);

}  // namespace polis
