#include "scene/tile_reader.hpp"

#include <algorithm>
#include <fstream>

namespace polis {

namespace fs = std::filesystem;

DecodedTile readTile(const fs::path& file, const ManifestTile& entry) {
  DecodedTile tile;
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) {
    tile.error = "cannot open";
    return tile;
  }
  std::vector<uint8_t> bytes(static_cast<std::size_t>(in.tellg()));
  in.seekg(0);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!in) {
    tile.error = "read failed";
    return tile;
  }
  if (!decodeTileFile(bytes, tile.content, tile.error)) return tile;
  const TileContent& c = tile.content;
  if (c.tile != entry.tile || c.pieces.size() != entry.pieces)
    tile.error = "holds tile " + std::to_string(c.tile.x) + "," + std::to_string(c.tile.y) + " with " +
                 std::to_string(c.pieces.size()) + " pieces; the manifest says " +
                 std::to_string(entry.tile.x) + "," + std::to_string(entry.tile.y) + " with " +
                 std::to_string(entry.pieces);
  return tile;
}

TileReader::TileReader() : m_thread([this] { run(); }) {}

TileReader::~TileReader() {
  {
    std::lock_guard lock(m_mutex);
    m_stop = true;
    m_queue.clear();
  }
  m_work.notify_all();
  m_thread.join();
}

bool TileReader::known(std::size_t slot) const {
  return m_results.count(slot) || m_reading == slot ||
         std::any_of(m_queue.begin(), m_queue.end(), [&](const Request& r) { return r.slot == slot; });
}

void TileReader::prefetch(std::size_t slot, const fs::path& file, const ManifestTile& entry) {
  {
    std::lock_guard lock(m_mutex);
    if (known(slot)) return;
    m_queue.push_back({slot, file, &entry});
  }
  m_work.notify_one();
}

std::optional<DecodedTile> TileReader::take(std::size_t slot, const fs::path& file,
                                            const ManifestTile& entry, bool wait) {
  std::unique_lock lock(m_mutex);
  if (wait) {
    if (!known(slot)) {
      m_queue.push_front({slot, file, &entry});
      m_work.notify_one();
    } else if (m_reading != slot && !m_results.count(slot)) {
      // Queued behind others: move it to the front.
      const auto it = std::find_if(m_queue.begin(), m_queue.end(), [&](const Request& r) { return r.slot == slot; });
      Request request = *it;
      m_queue.erase(it);
      m_queue.push_front(request);
    }
    m_done.wait(lock, [&] { return m_results.count(slot) > 0; });
  }
  const auto it = m_results.find(slot);
  if (it == m_results.end()) return std::nullopt;
  DecodedTile tile = std::move(it->second);
  m_results.erase(it);
  return tile;
}

void TileReader::keepOnly(const std::set<std::size_t>& wanted) {
  std::lock_guard lock(m_mutex);
  std::erase_if(m_queue, [&](const Request& r) { return !wanted.count(r.slot); });
  std::erase_if(m_results, [&](const auto& r) { return !wanted.count(r.first); });
}

std::size_t TileReader::pending() const {
  std::lock_guard lock(m_mutex);
  return m_queue.size() + (m_reading ? 1 : 0);
}

void TileReader::run() {
  std::unique_lock lock(m_mutex);
  for (;;) {
    m_work.wait(lock, [&] { return m_stop || !m_queue.empty(); });
    if (m_stop) return;
    const Request request = m_queue.front();
    m_queue.pop_front();
    m_reading = request.slot;
    lock.unlock();
    DecodedTile tile = readTile(request.file, *request.entry);
    lock.lock();
    m_reading.reset();
    m_results[request.slot] = std::move(tile);
    m_done.notify_all();
  }
}

}  // namespace polis
