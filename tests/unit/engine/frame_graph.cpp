// Barriers derived from declared uses (engine/frame_graph.hpp), checked without a device:
// schedule() computes what execute() records.
#include "engine/frame_graph.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace polis {
namespace {

VkImage fakeImage(uintptr_t value) { return reinterpret_cast<VkImage>(value); }

const VkImageSubresourceRange kColorRange{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
const VkImageSubresourceRange kDepthRange{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 4};

TEST(FrameGraph, ReadAfterWriteMakesTheWriteVisibleOnceToEachReader) {
  FrameGraph graph;
  const ResourceId lists = graph.resource("lights.lists");
  EXPECT_TRUE(graph.schedule({{lists, Access::ComputeWrite}}).empty());  // nothing before it

  const PassBarriers first = graph.schedule({{lists, Access::FragmentRead}});
  ASSERT_EQ(first.memory.size(), 1u);
  EXPECT_EQ(first.memory[0].srcStageMask, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
  EXPECT_EQ(first.memory[0].srcAccessMask, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  EXPECT_EQ(first.memory[0].dstStageMask, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);
  EXPECT_EQ(first.memory[0].dstAccessMask, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
  EXPECT_TRUE(first.images.empty());

  // A second fragment reader already sees the write; a copy does not yet.
  EXPECT_TRUE(graph.schedule({{lists, Access::FragmentRead}}).empty());
  const PassBarriers copy = graph.schedule({{lists, Access::TransferRead}});
  ASSERT_EQ(copy.memory.size(), 1u);
  EXPECT_EQ(copy.memory[0].dstAccessMask, VK_ACCESS_2_TRANSFER_READ_BIT);
}

TEST(FrameGraph, WriteAfterReadWaitsForTheReadersWithoutMemoryAccess) {
  FrameGraph graph;
  const ResourceId counters = graph.resource("frame.counters");
  graph.schedule({{counters, Access::TransferWrite}});
  graph.schedule({{counters, Access::FragmentWrite}});
  graph.schedule({{counters, Access::TransferRead}});
  // The next frame's clear: the copy must be done, its reads make nothing available.
  const PassBarriers clear = graph.schedule({{counters, Access::TransferWrite}});
  ASSERT_EQ(clear.memory.size(), 1u);
  EXPECT_EQ(clear.memory[0].srcStageMask, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT);
  EXPECT_EQ(clear.memory[0].srcAccessMask, 0u);
  EXPECT_EQ(clear.memory[0].dstAccessMask, VK_ACCESS_2_TRANSFER_WRITE_BIT);
}

TEST(FrameGraph, WriteAfterWriteMakesTheFirstAvailable) {
  FrameGraph graph;
  const ResourceId requests = graph.resource("facade.requests");
  graph.schedule({{requests, Access::TransferWrite}});
  const PassBarriers color = graph.schedule({{requests, Access::FragmentWrite}});
  ASSERT_EQ(color.memory.size(), 1u);
  EXPECT_EQ(color.memory[0].srcAccessMask, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  const PassBarriers compact = graph.schedule({{requests, Access::ComputeWrite}});
  ASSERT_EQ(compact.memory.size(), 1u);
  EXPECT_EQ(compact.memory[0].srcStageMask, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);
  EXPECT_EQ(compact.memory[0].srcAccessMask, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  EXPECT_EQ(compact.memory[0].dstStageMask, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
}

TEST(FrameGraph, BuffersWithTheSameSourceShareOneBarrier) {
  FrameGraph graph;
  const ResourceId a = graph.resource("a"), b = graph.resource("b");
  graph.schedule({{a, Access::ComputeWrite}, {b, Access::ComputeWrite}});
  const PassBarriers draw = graph.schedule({{a, Access::IndirectRead}, {b, Access::FragmentRead}});
  ASSERT_EQ(draw.memory.size(), 1u);
  EXPECT_EQ(draw.memory[0].dstStageMask,
            VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT |
                VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);
}

TEST(FrameGraph, ImagesChangeLayoutBetweenUsesAndDiscardFromUndefined) {
  FrameGraph graph;
  const ResourceId depth = graph.resource("targets.depth");
  graph.bindImage(depth, fakeImage(0x10), kColorRange);

  const PassBarriers prepass = graph.schedule({{depth, Access::DepthWrite, true}});
  ASSERT_EQ(prepass.images.size(), 1u);
  EXPECT_EQ(prepass.images[0].oldLayout, VK_IMAGE_LAYOUT_UNDEFINED);
  EXPECT_EQ(prepass.images[0].newLayout, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);

  // The colour pass tests against it: same layout, the writes made visible.
  const PassBarriers color = graph.schedule({{depth, Access::DepthRead}});
  ASSERT_EQ(color.images.size(), 1u);
  EXPECT_EQ(color.images[0].oldLayout, color.images[0].newLayout);
  EXPECT_EQ(color.images[0].srcAccessMask, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);

  const PassBarriers readback = graph.schedule({{depth, Access::TransferRead}});
  ASSERT_EQ(readback.images.size(), 1u);
  EXPECT_EQ(readback.images[0].oldLayout, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  EXPECT_EQ(readback.images[0].newLayout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  // Only the colour pass read since the write was made visible; its tests are the source.
  EXPECT_NE(readback.images[0].srcStageMask & VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT, 0u);

  // Next frame: cleared again, after the copy.
  const PassBarriers next = graph.schedule({{depth, Access::DepthWrite, true}});
  ASSERT_EQ(next.images.size(), 1u);
  EXPECT_EQ(next.images[0].oldLayout, VK_IMAGE_LAYOUT_UNDEFINED);
  EXPECT_EQ(next.images[0].srcStageMask & VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
            VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT);
}

TEST(FrameGraph, PersistentImagesKeepTheirContentsAcrossFrames) {
  FrameGraph graph;
  const ResourceId shadow = graph.resource("shadow.map");
  graph.bindImage(shadow, fakeImage(0x20), kDepthRange);
  // Never drawn yet but sampled (shadows off): put in its layout once.
  const PassBarriers first = graph.schedule({{shadow, Access::Sampled}});
  ASSERT_EQ(first.images.size(), 1u);
  EXPECT_EQ(first.images[0].newLayout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  EXPECT_EQ(first.images[0].subresourceRange.layerCount, 4u);
  EXPECT_TRUE(graph.schedule({{shadow, Access::Sampled}}).empty());  // the next frame: nothing

  graph.schedule({{shadow, Access::DepthWrite, true}});
  graph.schedule({{shadow, Access::Sampled}});
  // A cached map read again next frame without a redraw: its old layout, not UNDEFINED.
  EXPECT_TRUE(graph.schedule({{shadow, Access::Sampled}}).empty());
  const PassBarriers reuse = graph.schedule({{shadow, Access::DepthRead}});
  ASSERT_EQ(reuse.images.size(), 1u);
  EXPECT_EQ(reuse.images[0].oldLayout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
}

TEST(FrameGraph, ARecreatedImageStartsOver) {
  FrameGraph graph;
  const ResourceId color = graph.resource("targets.color");
  graph.bindImage(color, fakeImage(0x30), kColorRange);
  graph.schedule({{color, Access::ColorWrite, true}});
  graph.schedule({{color, Access::TransferRead}});
  // A new image at the same handle: no pending copy to wait for, no old layout.
  graph.bindImage(color, fakeImage(0x30), kColorRange, true);
  const PassBarriers first = graph.schedule({{color, Access::Sampled}});
  ASSERT_EQ(first.images.size(), 1u);
  EXPECT_EQ(first.images[0].oldLayout, VK_IMAGE_LAYOUT_UNDEFINED);
  EXPECT_EQ(first.images[0].srcStageMask, 0u);
}

TEST(FrameGraph, OnePassUsingAResourceTwiceWaitsForTheUnion) {
  FrameGraph graph;
  const ResourceId lists = graph.resource("lights.lists");
  graph.schedule({{lists, Access::FragmentRead}});
  // The cluster build clears (transfer) and then fills (compute): both wait for the readers.
  const PassBarriers build =
      graph.schedule({{lists, Access::TransferWrite}, {lists, Access::ComputeWrite}});
  ASSERT_EQ(build.memory.size(), 1u);
  EXPECT_EQ(build.memory[0].dstStageMask,
            VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
}

TEST(FrameGraph, NamesAreInternedAndStable) {
  FrameGraph graph;
  const ResourceId a = graph.resource("cull.draws");
  EXPECT_EQ(graph.resource("other"), a + 1);
  EXPECT_EQ(graph.resource("cull.draws"), a);
  EXPECT_EQ(graph.name(a), "cull.draws");
}

}  // namespace
}  // namespace polis
