#pragma once
// Range allocator over [0, capacity): the bookkeeping inside one device memory block, kept free of
// Vulkan so it is unit-testable. First fit over a coalesced free list; O(free ranges) per call,
// which is fine for the few hundred long-lived allocations a block holds.
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>

namespace polis {

class OffsetAllocator {
 public:
  explicit OffsetAllocator(uint64_t capacity);

  // Lowest offset that is a multiple of `alignment` (a power of two) with `size` bytes free
  // after it; nullopt when no free range fits. size must be > 0.
  std::optional<uint64_t> allocate(uint64_t size, uint64_t alignment);

  // Returns exactly a range allocate() handed out (same offset and size); adjacent free ranges
  // merge so that the space can be handed out again in one piece. Aborts on double free.
  void free(uint64_t offset, uint64_t size);

  uint64_t capacity() const { return capacity_; }
  uint64_t freeBytes() const { return free_bytes_; }
  size_t freeRangeCount() const { return free_.size(); }
  bool empty() const { return free_bytes_ == capacity_; }  // nothing allocated

 private:
  uint64_t capacity_;
  uint64_t free_bytes_;
  std::map<uint64_t, uint64_t> free_;  // offset -> size; never two adjacent entries
};

inline uint64_t alignUp(uint64_t value, uint64_t alignment) {
  return (value + alignment - 1) & ~(alignment - 1);
}

}  // namespace polis
