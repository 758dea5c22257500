#pragma once
// Pieces of a module (buffers and what belongs to them) that were replaced or removed while
// staged copies may still write into them. A piece whose buffer is still named by a recorded
// or running copy must not be destroyed (validation: "in use by a command buffer"); frames are
// synchronous, so only the staging copies matter, and each piece goes once the staging
// timeline passed the value that completes its copies: no host wait.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/staging.hpp"

namespace polis {

// Piece: anything with a `uint64_t staged_value` (stagingPendingValue() after its uploads).
template <typename Piece>
class RetiredPieces {
 public:
  void add(Piece piece) { pieces_.push_back(std::move(piece)); }
  std::size_t size() const { return pieces_.size(); }

  // Calls destroy(piece) for every piece whose copies are done.
  template <typename Destroy>
  void collect(const StagingRing& staging, Destroy&& destroy) {
    if (pieces_.empty()) return;
    const uint64_t completed = stagingCompleted(staging);
    std::erase_if(pieces_, [&](Piece& piece) {
      if (piece.staged_value > completed) return false;
      destroy(piece);
      return true;
    });
  }

  // At teardown, after the owner waited for the staging ring.
  template <typename Destroy>
  void destroyAll(Destroy&& destroy) {
    for (Piece& piece : pieces_) destroy(piece);
    pieces_.clear();
  }

 private:
  std::vector<Piece> pieces_;
};

}  // namespace polis
