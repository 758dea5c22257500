#include "engine/offset_allocator.hpp"

#include <iterator>

#include "engine/fatal.hpp"

namespace polis {

OffsetAllocator::OffsetAllocator(uint64_t capacity) : capacity_(capacity), free_bytes_(capacity) {
  if (capacity > 0) free_.emplace(0, capacity);
}

std::optional<uint64_t> OffsetAllocator::allocate(uint64_t size, uint64_t alignment) {
  ENGINE_REQUIRE(size > 0, "OffsetAllocator::allocate: size must be > 0");
  ENGINE_REQUIRE(alignment > 0 && (alignment & (alignment - 1)) == 0,
                 "OffsetAllocator::allocate: alignment must be a power of two");
  for (auto it = free_.begin(); it != free_.end(); ++it) {
    const uint64_t range_begin = it->first;
    const uint64_t range_end = it->first + it->second;
    const uint64_t offset = alignUp(range_begin, alignment);
    if (offset >= range_end || range_end - offset < size) continue;
    // Split: the padding before the aligned offset stays free, so does the tail after it.
    free_.erase(it);
    if (offset > range_begin) free_.emplace(range_begin, offset - range_begin);
    if (offset + size < range_end) free_.emplace(offset + size, range_end - (offset + size));
    free_bytes_ -= size;
    return offset;
  }
  return std::nullopt;
}

void OffsetAllocator::free(uint64_t offset, uint64_t size) {
  ENGINE_REQUIRE(size > 0 && offset + size <= capacity_,
                 "OffsetAllocator::free: range out of bounds");
  auto next = free_.lower_bound(offset);
  ENGINE_REQUIRE(next == free_.end() || next->first >= offset + size,
                 "OffsetAllocator::free: range overlaps free space (double free?)");
  if (next != free_.begin()) {
    auto previous = std::prev(next);
    ENGINE_REQUIRE(previous->first + previous->second <= offset,
                   "OffsetAllocator::free: range overlaps free space (double free?)");
  }
  uint64_t begin = offset;
  uint64_t end = offset + size;
  if (next != free_.end() && next->first == end) {
    end += next->second;
    next = free_.erase(next);
  }
  if (next != free_.begin()) {
    auto previous = std::prev(next);
    if (previous->first + previous->second == begin) {
      begin = previous->first;
      free_.erase(previous);
    }
  }
  free_.emplace(begin, end - begin);
  free_bytes_ += size;
}

}  // namespace polis
