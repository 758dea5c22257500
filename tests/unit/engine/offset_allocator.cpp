// The block sub-allocator's bookkeeping, without a device.
#include "engine/offset_allocator.hpp"

#include <gtest/gtest.h>

namespace polis {
namespace {

TEST(OffsetAllocator, SubAllocatesBackToBack) {
  OffsetAllocator allocator(1024);
  EXPECT_EQ(allocator.allocate(100, 1), 0u);
  EXPECT_EQ(allocator.allocate(100, 1), 100u);
  EXPECT_EQ(allocator.allocate(824, 1), 200u);
  EXPECT_EQ(allocator.freeBytes(), 0u);
  EXPECT_FALSE(allocator.allocate(1, 1).has_value());
}

TEST(OffsetAllocator, RespectsAlignmentAndKeepsThePadding) {
  OffsetAllocator allocator(4096);
  EXPECT_EQ(allocator.allocate(10, 1), 0u);
  EXPECT_EQ(allocator.allocate(64, 256), 256u);  // padding [10, 256) stays free
  EXPECT_EQ(allocator.allocate(200, 4), 12u);    // and is used by a later small allocation
  for (uint64_t alignment : {1u, 2u, 16u, 64u, 1024u}) {
    std::optional<uint64_t> offset = allocator.allocate(3, alignment);
    ASSERT_TRUE(offset.has_value());
    EXPECT_EQ(*offset % alignment, 0u) << "alignment " << alignment;
  }
}

TEST(OffsetAllocator, FreedSpaceIsReusedAndCoalesced) {
  OffsetAllocator allocator(300);
  const uint64_t a = *allocator.allocate(100, 1);
  const uint64_t b = *allocator.allocate(100, 1);
  const uint64_t c = *allocator.allocate(100, 1);
  allocator.free(b, 100);
  EXPECT_EQ(allocator.allocate(100, 1), b);  // first fit finds the hole
  allocator.free(a, 100);
  allocator.free(c, 100);
  allocator.free(b, 100);  // merges with both neighbours
  EXPECT_EQ(allocator.freeRangeCount(), 1u);
  EXPECT_TRUE(allocator.empty());
  EXPECT_EQ(allocator.allocate(300, 1), 0u);  // the whole range in one piece again
}

TEST(OffsetAllocator, FailsWhenFragmentedAndRecovers) {
  OffsetAllocator allocator(400);
  uint64_t offsets[4];
  for (uint64_t& offset : offsets) offset = *allocator.allocate(100, 1);
  allocator.free(offsets[0], 100);
  allocator.free(offsets[2], 100);
  EXPECT_EQ(allocator.freeBytes(), 200u);
  EXPECT_FALSE(allocator.allocate(150, 1).has_value());  // 200 free, but in two holes
  allocator.free(offsets[1], 100);
  EXPECT_EQ(allocator.allocate(150, 1), 0u);
}

TEST(OffsetAllocator, AlignedRequestThatDoesNotFitAfterPaddingIsSkipped) {
  OffsetAllocator allocator(1024);
  *allocator.allocate(1, 1);                               // [0, 1)
  EXPECT_EQ(allocator.allocate(1000, 512), std::nullopt);  // aligned to 512 only 512 bytes remain
  EXPECT_EQ(allocator.allocate(512, 512), 512u);
}

TEST(OffsetAllocatorDeathTest, DoubleFreeAborts) {
  OffsetAllocator allocator(100);
  const uint64_t a = *allocator.allocate(10, 1);
  allocator.free(a, 10);
  EXPECT_DEATH(allocator.free(a, 10), "double free");
}

TEST(AlignUp, RoundsToPowerOfTwo) {
  EXPECT_EQ(alignUp(0, 16), 0u);
  EXPECT_EQ(alignUp(1, 16), 16u);
  EXPECT_EQ(alignUp(16, 16), 16u);
  EXPECT_EQ(alignUp(17, 64), 64u);
}

}  // namespace
}  // namespace polis
