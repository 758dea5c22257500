#pragma once
// Reads and decodes baked tile files on a thread of its own, so a frame that streams tiles in
// only uploads them: the disk and the decoding (checksum, decompression) stay off the frame.
// Requests are by slot number (the loader's); a slot is read once until its result is taken.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>

#include "scene/tile_manifest.hpp"
#include "city/tile_file.hpp"

namespace polis {

struct DecodedTile {
  TileContent content;
  std::string error;  // empty: content holds the tile the manifest entry describes
};

// The file read and checked against its manifest entry (tile index, piece count).
DecodedTile readTile(const std::filesystem::path& file, const ManifestTile& entry);

class TileReader {
 public:
  TileReader();
  ~TileReader();  // abandons queued requests, waits for the one being read
  TileReader(const TileReader&) = delete;
  TileReader& operator=(const TileReader&) = delete;

  // Queued behind earlier requests; nothing happens when `slot` is queued, being read or done.
  void prefetch(std::size_t slot, const std::filesystem::path& file, const ManifestTile& entry);
  // The result for `slot` if it is done. With `wait`, reads it first if needed (ahead of the
  // queue) and blocks until it is done.
  std::optional<DecodedTile> take(std::size_t slot, const std::filesystem::path& file,
                                  const ManifestTile& entry, bool wait);
  // Drops queued requests and finished results of slots not in `wanted` (the camera moved
  // on), bounding the memory decoded tiles hold.
  void keepOnly(const std::set<std::size_t>& wanted);
  std::size_t pending() const;  // queued or being read

 private:
  struct Request {
    std::size_t slot;
    std::filesystem::path file;
    const ManifestTile* entry;
  };
  void run();
  bool known(std::size_t slot) const;  // queued, being read or done; needs m_mutex

  mutable std::mutex m_mutex;
  std::condition_variable m_work, m_done;
  std::deque<Request> m_queue;
  std::optional<std::size_t> m_reading;
  std::map<std::size_t, DecodedTile> m_results;
  bool m_stop = false;
  std::thread m_thread;  // last: starts after the members it uses exist
};

}  // namespace polis
