#pragma once
// The one interface every kind of geometry implements. The frame pipeline calls, per frame,
// each module in draw order (engine/module_registry.hpp), for the passes it declares
// (passes()):
//   update()            before the frame records, the last frame finished: replace buffers,
//                       stage uploads (the frame waits for them on the GPU)
//   prepare(frame)      outside rendering: per-frame data, clears and copies of its own
//   cull(frame)         kPassCull, when the frame culls: the GPU culling dispatches that write
//                       the draw lists ("cull.draws") the camera's passes read
//   depth(pass)         depth only (kPassDepth: the prepass; kPassShadow: each sun shadow
//                       cascade, PassKind::Shadow, the frame set's view_proj then the cascade's)
//   color(pass)         shading; after a prepass with depth EQUAL and writes off
//   transparent(pass)   after every module's color(): glass, rain, particles
//   afterColor(frame)   kPassAfterColor: outside rendering once every colour() is recorded
//                       (compute over what the colour shaders wrote)
//   detail(pass)        kPassDetail: a graphics pass of its own after that, colour and depth
//                       loaded; the module brings its own pipelines
// Each pass is a frame graph pass (engine/frame_graph.hpp): the frame pipeline declares the
// targets, light lists, shadow maps and draw lists; a module declares what else it reads and
// writes across passes in declareUses(), and the barriers follow from that.
// Modules bind their own pipelines and buffers; the frame set (set 0, FrameUniforms) is bound
// by the frame pipeline before depth/color/transparent, so every module's pipeline layout
// must start with GpuContext::frame_set_layout. Colour fragment shaders declare
// layout(early_fragment_tests) and call countShadedFragment() (shaders/shared/frame_counters.glsl)
// so that FrameResult::color_shaded_fragments covers every module.
#include <vulkan/vulkan.h>

#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/frame_graph.hpp"
#include "engine/frustum.hpp"
#include "engine/pipeline.hpp"
#include "engine/renderer.hpp"
#include "shaders/shared/frame_data.h"

namespace polis {

struct Device;
struct MemoryAllocator;
struct StagingRing;

// What a module needs to create its resources and pipelines. Outlives every module.
struct GpuContext {
  const Device& device;
  MemoryAllocator& allocator;
  StagingRing& staging;  // uploads; the frame pipeline waits for them before drawing
  VkDescriptorSetLayout frame_set_layout;
  VkPipelineLayout frame_layout;  // set 0 only: for modules with no resources of their own
  // The frame set's bindings as the shaders declare them (engine/shader_reflection.hpp).
  std::span<const VkDescriptorSetLayoutBinding> frame_set_bindings;
  VkFormat color_format;
  VkFormat depth_format;
};

struct FrameContext {
  VkCommandBuffer command_buffer;
  const gpu::FrameUniforms& uniforms;
  const Camera& camera;
  const FrameOptions& options;
};

enum class PassKind {
  DepthPrepass,       // depth attachment only
  Shadow,             // depth only into a shadow cascade (engine/shadow_maps): the depth
                      // pipelines, drawn from the sun, never the camera-culled lists
  ColorAfterPrepass,  // depth loaded, test EQUAL, no writes
  ColorOnly,          // no prepass ran: depth test GREATER with writes
  Detail,             // kPassDetail, after afterColor(): colour and depth loaded; the module
                      // brings its own depth and colour pipelines (facade detail meshes)
};

struct PassContext {
  VkCommandBuffer command_buffer;
  PassKind kind;
  // A shadow cascade's sides (its box across the sun's direction; no near or far test, the
  // casters reach towards the sun): pieces wholly outside cast nothing into it and are
  // skipped. Null: draw every piece (the camera's passes, and frames without culling).
  const Frustum* casters = nullptr;

  // Whether a piece with bounds [lo, hi] may put depth into this pass.
  bool mayDraw(glm::vec3 lo, glm::vec3 hi) const { return !casters || mayBeVisible(*casters, lo, hi); }

  // The camera's culled draw lists hold what the camera sees; a shadow cascade also needs the
  // casters outside the view, so its pass draws everything.
  bool viewCulled() const { return kind != PassKind::Shadow; }

  // The variant of a module's pipelines that belongs to this pass.
  VkPipeline select(const PassPipelines& pipelines) const {
    switch (kind) {
      case PassKind::DepthPrepass:
      case PassKind::Shadow:
        return pipelines.depth;
      case PassKind::ColorAfterPrepass:
        return pipelines.color_equal;
      case PassKind::ColorOnly:
      case PassKind::Detail:
        return pipelines.color_write;
    }
    return VK_NULL_HANDLE;
  }
};

// The passes a module takes part in (RenderModule::passes()).
enum PassBits : uint32_t {
  kPassDepth = 1u << 0,
  kPassShadow = 1u << 1,
  kPassColor = 1u << 2,
  kPassTransparent = 1u << 3,
  kPassAfterColor = 1u << 4,
  kPassDetail = 1u << 5,
  kPassCull = 1u << 6,
  kPassPrepare = 1u << 7,  // for declareUses only: prepare() always runs
};
inline constexpr uint32_t kOpaquePasses = kPassDepth | kPassShadow | kPassColor | kPassTransparent;

class RenderModule {
 public:
  virtual ~RenderModule() = default;
  virtual const char* name() const = 0;
  // The passes this frame calls the module in (PassBits); may change between frames. The
  // after-colour stage and the detail pass run only when some module declares them.
  virtual uint32_t passes() const { return kOpaquePasses; }
  // Default: static geometry has nothing to do per frame.
  virtual void update() {}
  virtual void prepare(FrameContext& frame) {}
  virtual void cull(FrameContext& frame) {}
  // The module's own resources it touches in `pass` (one PassBits bit), named for the frame
  // graph: e.g. a buffer cleared in prepare and written by its colour shaders. Called before
  // the pass records (for kPassPrepare, before prepare(): decide from frame.options).
  virtual void declareUses(uint32_t pass, const FrameContext& frame, FrameUses& uses) const {}
  virtual void depth(PassContext& pass) = 0;
  virtual void color(PassContext& pass) = 0;
  virtual void transparent(PassContext& pass) {}
  // After the frame finished on the GPU: modules that cull add what they drew of how many
  // (read back from the cull pass); ends in FrameResult::culling.
  virtual void reportCulling(std::vector<CullCount>& counts) const {}
  // What the module's options ask of the whole frame, before it is recorded.
  struct FrameRequests {
    uint32_t uniform_flags = 0;  // into FrameUniforms::flags.x (shaders/shared/frame_data.h)
    bool no_shadows = false;     // skip the sun's shadow cascades
  };
  virtual void frameRequests(const FrameOptions& options, FrameRequests& requests) const {}
  // After the frame finished on the GPU: figures the module owns, named "<module>.<figure>",
  // into FrameResult::statistics. `counters` is the frame set's counter block, written by the
  // shaders only when options.pipeline_statistics.
  virtual void reportStatistics(const gpu::FrameCounters& counters, const FrameOptions& options,
                                std::vector<ModuleStatistic>& out) const {}
  virtual void afterColor(FrameContext& frame) {}
  virtual void detail(PassContext& pass) {}
};

}  // namespace polis
