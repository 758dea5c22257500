#pragma once
// A small frame graph (in the spirit of Granite's render graph): each frame the passes are
// added in execution order with the resources they read and write, by name; the barriers
// between them (memory dependencies, execution dependencies for write-after-read, image layout
// transitions) are derived from each use and the resource's previous one, and recorded before
// the pass. Nothing between passes is placed by hand.
//
// Resources persist across frames: a resource's state (layout, last writer, readers since) is
// carried into the next frame, so history (last frame's depth, cached shadow maps) needs
// nothing more than a pass that reads it without `discard`. A use that discards (a clear, a
// redraw of every texel) transitions images from UNDEFINED.
//
// Within one pass a module orders its own commands itself (a multi-dispatch compute, a clear
// before its own atomics); what crosses passes is declared.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace polis {

struct TimestampQueries;  // engine/timestamps.hpp

// How a pass touches a resource; each maps to pipeline stages, accesses and (images) a layout.
enum class Access : uint8_t {
  TransferWrite,   // fills, clears, copies into (images: TRANSFER_DST_OPTIMAL)
  TransferRead,    // copies from (images: TRANSFER_SRC_OPTIMAL)
  ComputeRead,     // storage reads in compute shaders
  ComputeWrite,    // storage writes (and atomics) in compute shaders
  FragmentRead,    // storage reads in fragment shaders
  FragmentWrite,   // storage writes (and atomics) in fragment shaders
  IndirectRead,    // draw commands, counts and instance attributes (vertex input or storage)
  VertexRead,      // vertex buffers
  Sampled,         // sampled by fragment shaders (images: SHADER_READ_ONLY_OPTIMAL)
  DepthWrite,      // depth attachment, tested and written
  DepthRead,       // depth attachment, tested only (layout kept: DEPTH_ATTACHMENT_OPTIMAL)
  ColorWrite,      // colour attachment, written (and blended)
  HostRead,        // mapped memory the host reads after the frame's fence
};

struct AccessInfo {
  VkPipelineStageFlags2 stages;
  VkAccessFlags2 access;
  VkImageLayout layout;  // for images
  bool writes;
};
AccessInfo accessInfo(Access access);

using ResourceId = uint32_t;

struct ResourceUse {
  ResourceId resource;
  Access access;
  bool discard = false;  // the contents before this use are not needed
};

// The barriers one pass needs before it, as recorded (kept for tests and for debugging).
struct PassBarriers {
  std::vector<VkMemoryBarrier2> memory;       // buffers: one per source/destination pair
  std::vector<VkImageMemoryBarrier2> images;  // with layout transitions
  bool empty() const { return memory.empty() && images.empty(); }
};

class FrameGraph {
 public:
  // The resource called `name`, registered on first use; ids are stable for the graph's life.
  ResourceId resource(std::string_view name);
  // Binds an image (and the subresources passes use) to a resource. A different image than
  // before, or one `recreated` (a handle may come back equal), starts from UNDEFINED with no
  // pending work.
  void bindImage(ResourceId id, VkImage image, const VkImageSubresourceRange& range,
                 bool recreated = false);
  // Forgets a resource's state (its memory was destroyed and recreated elsewhere).
  void resetState(ResourceId id);

  // Passes of this frame, in the order they execute. `record` may be empty (a pass that only
  // hands resources on, such as the host reading the readbacks). Passes with the same timer
  // name in a row share one GPU timestamp slot; an empty timer: not timed.
  void addPass(std::string name, std::vector<ResourceUse> uses,
               std::function<void(VkCommandBuffer)> record, std::string timer = {});
  // Records every pass added since the last execute, each preceded by its derived barriers,
  // and clears the pass list (resource states carry over). `timestamps` may be null. A frame
  // may execute in several parts (passes that depend on what earlier ones decided).
  void execute(VkCommandBuffer command_buffer, TimestampQueries* timestamps);
  // Starts a frame's schedule record (lastSchedule()).
  void beginFrame() { last_.clear(); }

  // Derives the barriers of a pass with `uses` from the current states and advances them,
  // without recording: what execute() does per pass.
  PassBarriers schedule(const std::vector<ResourceUse>& uses);
  // The passes and barriers of the frame so far, for tests.
  const std::vector<std::pair<std::string, PassBarriers>>& lastSchedule() const { return last_; }
  std::string_view name(ResourceId id) const { return resources_[id].name; }

 private:
  struct State {
    std::string name;
    VkImage image = VK_NULL_HANDLE;  // null: a buffer (global memory barriers)
    VkImageSubresourceRange range{};
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    // The last write not yet made visible to every later reader, and who saw it already.
    VkPipelineStageFlags2 write_stages = 0;
    VkAccessFlags2 write_access = 0;
    VkPipelineStageFlags2 visible_stages = 0;
    VkAccessFlags2 visible_access = 0;
    VkPipelineStageFlags2 read_stages = 0;  // readers since the last write (write-after-read)
  };
  struct Pass {
    std::string name;
    std::vector<ResourceUse> uses;
    std::function<void(VkCommandBuffer)> record;
    std::string timer;
  };

  std::vector<State> resources_;
  std::vector<Pass> passes_;
  std::vector<std::pair<std::string, PassBarriers>> last_;
};

void recordBarriers(VkCommandBuffer command_buffer, const PassBarriers& barriers);

// Collects the uses of one pass by resource name (RenderModule::declareUses).
class FrameUses {
 public:
  FrameUses(FrameGraph& graph, std::vector<ResourceUse>& uses) : graph_(graph), uses_(uses) {}
  void add(std::string_view resource, Access access, bool discard = false) {
    uses_.push_back({graph_.resource(resource), access, discard});
  }

 private:
  FrameGraph& graph_;
  std::vector<ResourceUse>& uses_;
};

}  // namespace polis
