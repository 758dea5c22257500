// Baked tile and base files (city/tile_file): decoded into content, or refused with a reason.
// The first byte picks what the rest is: bit 0 tile or base file; bit 1 set, the raw file
// (header checks: magic, version, size, checksum); clear, a payload the harness wraps in a
// valid header with its checksum, so mutations reach the payload decoder instead of dying at
// the checksum.
#include <cstdint>
#include <cstdlib>
#include <span>
#include <string>
#include <vector>

#include "city/tile_file.hpp"

namespace {

void putU32(std::vector<uint8_t>& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
}

std::vector<uint8_t> wrapped(polis::TileFileKind kind, std::span<const uint8_t> payload) {
  std::vector<uint8_t> file(polis::kTileFileMagic, polis::kTileFileMagic + 8);
  putU32(file, polis::kTileFormatVersion);
  putU32(file, uint32_t(kind));
  const uint64_t size = payload.size();
  putU32(file, uint32_t(size));
  putU32(file, uint32_t(size >> 32));
  putU32(file, polis::crc32(payload));
  putU32(file, 0);
  file.insert(file.end(), payload.begin(), payload.end());
  return file;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const uint8_t mode = data[0];
  const std::span<const uint8_t> rest(data + 1, size - 1);
  const auto kind = (mode & 1) ? polis::TileFileKind::Base : polis::TileFileKind::Tile;
  const std::vector<uint8_t> file =
      (mode & 2) ? std::vector<uint8_t>(rest.begin(), rest.end()) : wrapped(kind, rest);
  std::string error;
  if (kind == polis::TileFileKind::Tile) {
    polis::TileContent tile;
    const bool ok = polis::decodeTileFile(file, tile, error);
    if (ok == !error.empty()) std::abort();
    // What decodes, encodes and decodes again to the same content: written back, it reads as
    // it was read (the input itself need not be canonical: any non-zero byte is a true flag).
    if (ok) {
      const std::vector<uint8_t> once = polis::encodeTileFile(tile);
      polis::TileContent again;
      std::string again_error;
      if (!polis::decodeTileFile(once, again, again_error)) std::abort();
      if (polis::encodeTileFile(again) != once) std::abort();
    }
  } else {
    polis::BaseContent base;
    const bool ok = polis::decodeBaseFile(file, base, error);
    if (ok == !error.empty()) std::abort();
  }
  return 0;
}
