#include "scene/tile_loader.hpp"
#include "scene/city_inputs.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "city/city_tiles.hpp"
#include "city/tile_file.hpp"
#include "engine/memory.hpp"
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
  m_stats.budget_bytes = m_options.budget_bytes;
}

glm::dvec2 TileLoader::copyOffset(uint32_t copy) const {
  const auto columns = static_cast<uint32_t>(std::ceil(std::sqrt(static_cast<double>(m_options.repeat))));
  const glm::ivec2 cell(static_cast<int>(copy % columns), static_cast<int>(copy / columns));
  return glm::dvec2(cell * m_copy_step) * m_manifest.tile_size_m;
}

uint64_t TileLoader::estimate(const Slot& slot) const {
  // Until a tile has loaded, assume half as much again as the manifest says (per-piece buffers
  // and culling data come on top of its vertices, indices and walls).
  const double scale = m_stats.resident_manifest_bytes
                           ? double(m_stats.resident_bytes) / double(m_stats.resident_manifest_bytes)
                           : 1.5;
  return static_cast<uint64_t>(double(slot.entry->gpu_bytes) * std::max(scale, 1.0));
}

TileLoader::LoadResult TileLoader::load(Slot& slot, DecodedTile tile) {
  if (!tile.error.empty()) {
    // Once per file: every copy of it is marked failed with it.
    const fs::path file = m_dir / slot.entry->file;
    m_diagnostics.warn("bad-tile", file.string(), tile.error + "; tile left out");
    for (Slot& s : m_slots)
      if (s.entry == slot.entry) s.state = Slot::State::Failed;
    return LoadResult::BadFile;
  }
  const glm::dvec2 offset = copyOffset(slot.copy);
  slot.device_bytes = 0;
  try {
    for (TilePiece& piece : tile.content.pieces) {
      if (slot.copy != 0) offsetMesh(piece.mesh, offset);
      slot.device_bytes += setCityPiece(m_renderer, tilePieceKey(slot.tile, piece.batch), piece.mesh);
      slot.batches.push_back(piece.batch);
    }
  } catch (const GpuMemoryExhausted& e) {
    // The city degrades instead of stopping: this tile stays out, and the budget shrinks to what
    // fits, so later updates make room by unloading the farthest tiles first.
    for (uint32_t batch : slot.batches) removeBuildingsPiece(m_renderer, tilePieceKey(slot.tile, batch));
    slot.batches.clear();
    slot.device_bytes = 0;
    m_options.budget_bytes = m_stats.resident_bytes;
    m_stats.budget_bytes = m_options.budget_bytes;
    if (m_stats.out_of_memory++ == 0)
      m_diagnostics.warn("gpu-memory", (m_dir / slot.entry->file).string(),
                         std::string(e.what()) + "; tile left out, resident tiles limited to " +
                             std::to_string(m_options.budget_bytes >> 20) + " MiB from here on");
    return LoadResult::OutOfMemory;
  }
  slot.state = Slot::State::Resident;
  ++m_stats.resident;
  ++m_stats.loaded;
  m_stats.resident_bytes += slot.device_bytes;
  m_stats.resident_manifest_bytes += slot.entry->gpu_bytes;
  m_stats.resident_buildings += slot.entry->buildings;
  return LoadResult::Resident;
}

void TileLoader::unload(Slot& slot) {
  for (uint32_t batch : slot.batches) removeBuildingsPiece(m_renderer, tilePieceKey(slot.tile, batch));
  slot.batches.clear();
  slot.state = Slot::State::Absent;
  --m_stats.resident;
  ++m_stats.unloaded;
  m_stats.resident_bytes -= slot.device_bytes;
  m_stats.resident_manifest_bytes -= slot.entry->gpu_bytes;
  m_stats.resident_buildings -= slot.entry->buildings;
  slot.device_bytes = 0;
}

std::size_t TileLoader::update(glm::dvec3 eye, bool wait) {
  const glm::vec2 p(eye);
  for (Slot& s : m_slots) {
    const glm::vec2 d = glm::max(glm::max(s.lo - p, p - s.hi), glm::vec2(0));
    s.distance_m = glm::length(d);
  }
  std::stable_sort(m_order.begin(), m_order.end(),
                   [](const Slot* a, const Slot* b) { return a->distance_m < b->distance_m; });
  const bool read_here = m_options.read_ahead == 0;
  std::size_t loaded = 0;
  uint64_t uploaded = 0;
  auto far_end = m_order.end();  // resident tiles beyond the wanted one are the ones to give up
  auto it = m_order.begin();
  for (; it != m_order.end() && it < far_end; ++it) {
    Slot& slot = **it;
    if (slot.state != Slot::State::Absent) continue;
    const uint64_t bytes = estimate(slot);
    if (uploaded > 0 && uploaded + bytes > m_options.upload_bytes_per_frame) break;
    // Room for it: the farthest resident tiles go first; none nearer than this one does.
    while (m_stats.resident_bytes + bytes > m_options.budget_bytes) {
      while (far_end > it + 1 && (*(far_end - 1))->state != Slot::State::Resident) --far_end;
      if (far_end <= it + 1) break;
      unload(**(far_end - 1));
      --far_end;
    }
    if (m_stats.resident_bytes + bytes > m_options.budget_bytes) break;
    const fs::path file = m_dir / slot.entry->file;
    std::optional<DecodedTile> tile;
    if (read_here) {
      tile = readTile(file, *slot.entry);
    } else {
      tile = m_reader.take(index(slot), file, *slot.entry, false);
      if (tile) ++m_stats.read_ahead;
      else if (wait) tile = m_reader.take(index(slot), file, *slot.entry, true);
      else break;  // nearest first: the reader is on it (below)
    }
    const uint64_t before = m_stats.resident_bytes;
    const LoadResult result = load(slot, std::move(*tile));
    if (result == LoadResult::Resident) uploaded += m_stats.resident_bytes - before;
    // No memory: stop here; the next update makes room under the lowered budget.
    if (result == LoadResult::OutOfMemory) break;
    ++loaded;  // a failed file counts too: it changed what the next update sees
  }
  if (!read_here) {
    // The next missing tiles in distance order, read while the frames draw; queued reads of
    // tiles no longer among them are dropped.
    std::set<std::size_t> wanted;
    for (; it != m_order.end() && wanted.size() < m_options.read_ahead; ++it)
      if ((*it)->state == Slot::State::Absent) wanted.insert(index(**it));
    m_reader.keepOnly(wanted);
    for (auto w = m_order.begin(); w != m_order.end(); ++w)
      if (wanted.count(index(**w))) m_reader.prefetch(index(**w), m_dir / (*w)->entry->file, *(*w)->entry);
  }
  m_stats.failed = static_cast<std::size_t>(
      std::count_if(m_slots.begin(), m_slots.end(), [](const Slot& s) { return s.state == Slot::State::Failed; }));
  return loaded;
}

std::vector<TileStatus> TileLoader::status() const {
  std::vector<TileStatus> all;
  for (const Slot& s : m_slots)
    all.push_back({s.tile, s.copy, s.state == Slot::State::Resident, s.state == Slot::State::Failed,
                   s.distance_m, s.device_bytes});
  return all;
}

void TileLoader::settle(glm::dvec3 eye) {
  while (update(eye, true) > 0) {
  }
}

}  // namespace polis
