#include "apps/tile_loader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "city/city_tiles.hpp"
#include "city/tile_file.hpp"
#include "engine/renderer.hpp"

namespace polis {

namespace fs = std::filesystem;

namespace {

void offsetMesh(CityMesh& mesh, glm::dvec2 offset) {
  const glm::vec3 d(static_cast<float>(offset.x), static_cast<float>(offset.y), 0.0f);
  for (CityVertex& v : mesh.vertices) v.position += d;
  for (BuildingDraw& b : mesh.buildings) b.bounds_min += d, b.bounds_max += d;
  for (FacadeFrame& f : mesh.facades) {
    f.start_base += d, f.end_top += d;
    f.origin += glm::dvec3(offset, 0.0);
  }
  mesh.bounds_min += d, mesh.bounds_max += d;
}

bool readBytes(const fs::path& file, std::vector<uint8_t>& bytes, std::string& error) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) {
    error = "cannot open";
    return false;
  }
  bytes.resize(static_cast<std::size_t>(in.tellg()));
  in.seekg(0);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!in) error = "read failed";
  return static_cast<bool>(in);
}

}  // namespace

TileLoader::TileLoader(Renderer& renderer, const fs::path& dir, const TileManifest& manifest,
                       const TileLoaderOptions& options, Diagnostics& diagnostics)
    : m_renderer(renderer), m_dir(dir), m_manifest(manifest), m_options(options),
      m_diagnostics(diagnostics) {
  m_options.repeat = std::max<uint32_t>(m_options.repeat, 1);
  // Copies one tile apart beyond the city's extent, so no two copies share a tile index.
  glm::ivec2 lo(0), hi(0);
  bool any = false;
  for (const ManifestTile& t : m_manifest.tiles) {
    lo = any ? glm::min(lo, t.tile) : t.tile;
    hi = any ? glm::max(hi, t.tile) : t.tile;
    any = true;
  }
  m_copy_step = hi - lo + glm::ivec2(2);
  const double tile_m = m_manifest.tile_size_m;
  for (uint32_t copy = 0; copy < m_options.repeat; ++copy) {
    const glm::dvec2 offset = copyOffset(copy);
    const glm::ivec2 step = glm::ivec2(glm::round(offset / tile_m));
    for (const ManifestTile& t : m_manifest.tiles) {
      Slot slot;
      slot.entry = &t;
      slot.copy = copy;
      slot.tile = t.tile + step;
      slot.lo = glm::vec2(t.bounds_min) + glm::vec2(offset);
      slot.hi = glm::vec2(t.bounds_max) + glm::vec2(offset);
      m_slots.push_back(slot);
      m_stats.total_buildings += t.buildings;
    }
  }
  // m_manifest is not moved from here on: the slots point into its tiles.
  for (Slot& s : m_slots) m_order.push_back(&s);
  m_stats.tiles = m_slots.size();
}

glm::dvec2 TileLoader::copyOffset(uint32_t copy) const {
  const auto columns = static_cast<uint32_t>(std::ceil(std::sqrt(static_cast<double>(m_options.repeat))));
  const glm::ivec2 cell(static_cast<int>(copy % columns), static_cast<int>(copy / columns));
  return glm::dvec2(cell * m_copy_step) * m_manifest.tile_size_m;
}

bool TileLoader::load(Slot& slot) {
  const fs::path file = m_dir / slot.entry->file;
  std::vector<uint8_t> bytes;
  std::string error;
  TileContent content;
  if (readBytes(file, bytes, error) && decodeTileFile(bytes, content, error)) {
    if (content.tile != slot.entry->tile || content.pieces.size() != slot.entry->pieces)
      error = "holds tile " + std::to_string(content.tile.x) + "," + std::to_string(content.tile.y) +
              " with " + std::to_string(content.pieces.size()) + " pieces; the manifest says " +
              std::to_string(slot.entry->tile.x) + "," + std::to_string(slot.entry->tile.y) +
              " with " + std::to_string(slot.entry->pieces);
  }
  if (!error.empty()) {
    // Once per file: every copy of it is marked failed with it.
    m_diagnostics.warn("bad-tile", file.string(), error + "; tile left out");
    for (Slot& s : m_slots)
      if (s.entry == slot.entry) s.state = Slot::State::Failed;
    return false;
  }
  const glm::dvec2 offset = copyOffset(slot.copy);
  for (TilePiece& piece : content.pieces) {
    if (slot.copy != 0) offsetMesh(piece.mesh, offset);
    m_renderer.setCityPiece(tilePieceKey(slot.tile, piece.batch), piece.mesh);
    slot.batches.push_back(piece.batch);
  }
  slot.state = Slot::State::Resident;
  ++m_stats.resident;
  ++m_stats.loaded;
  m_stats.resident_bytes += slot.entry->gpu_bytes;
  m_stats.resident_buildings += slot.entry->buildings;
  return true;
}

void TileLoader::unload(Slot& slot) {
  for (uint32_t batch : slot.batches) m_renderer.removeCityPiece(tilePieceKey(slot.tile, batch));
  slot.batches.clear();
  slot.state = Slot::State::Absent;
  --m_stats.resident;
  ++m_stats.unloaded;
  m_stats.resident_bytes -= slot.entry->gpu_bytes;
  m_stats.resident_buildings -= slot.entry->buildings;
}

std::size_t TileLoader::update(glm::dvec3 eye) {
  const glm::vec2 p(eye);
  for (Slot& s : m_slots) {
    const glm::vec2 d = glm::max(glm::max(s.lo - p, p - s.hi), glm::vec2(0));
    s.distance_m = glm::length(d);
  }
  std::stable_sort(m_order.begin(), m_order.end(),
                   [](const Slot* a, const Slot* b) { return a->distance_m < b->distance_m; });
  std::size_t loaded = 0;
  uint64_t uploaded = 0;
  auto far_end = m_order.end();  // resident tiles beyond the wanted one are the ones to give up
  for (auto it = m_order.begin(); it != m_order.end() && it < far_end; ++it) {
    Slot& slot = **it;
    if (slot.state != Slot::State::Absent) continue;
    if (uploaded > 0 && uploaded + slot.entry->gpu_bytes > m_options.upload_bytes_per_frame) break;
    // Room for it: the farthest resident tiles go first; none nearer than this one does.
    while (m_stats.resident_bytes + slot.entry->gpu_bytes > m_options.budget_bytes) {
      while (far_end > it + 1 && (*(far_end - 1))->state != Slot::State::Resident) --far_end;
      if (far_end <= it + 1) break;
      unload(**(far_end - 1));
      --far_end;
    }
    if (m_stats.resident_bytes + slot.entry->gpu_bytes > m_options.budget_bytes) break;
    ++loaded;  // a failed file counts too: it changed what the next update sees
    if (load(slot)) uploaded += slot.entry->gpu_bytes;
  }
  m_stats.failed = static_cast<std::size_t>(
      std::count_if(m_slots.begin(), m_slots.end(), [](const Slot& s) { return s.state == Slot::State::Failed; }));
  return loaded;
}

void TileLoader::settle(glm::dvec3 eye) {
  while (update(eye) > 0) {
  }
}

}  // namespace polis
