#include "engine/frame_pipeline.hpp"

#include <algorithm>
#include <cstring>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "engine/camera.hpp"
#include "engine/cluster_math.hpp"
#include "engine/device.hpp"
#include "engine/atmosphere_uniforms.hpp"
#include "engine/scene_look.hpp"
#include "engine/shader_reflection.hpp"
#include "engine/staging.hpp"
#include "engine/tonemap.hpp"
#include "engine/vk_check.hpp"

namespace polis {
namespace {

constexpr uint32_t kMaxExtent = 16384;
constexpr uint32_t kMaxTimedPasses = 11;
constexpr uint32_t kDepthStatistics = 0;
constexpr uint32_t kColorStatistics = 1;
constexpr std::string_view kFrameSetShaders[] = {
    "mesh.vert",          "mesh.frag",           "ground.frag",           "instanced.vert",
    "facade.vert",        "facade_flat.frag",    "facade_proxy.vert",     "facade_detail.vert",
    "facade_detail.frag", "facade_detail_depth.frag", "lamp_glow.vert",   "lamp_glow.frag",
    "sky.vert",           "sky.frag",            "precipitation.vert",    "precipitation.frag",
    "fill_reference.vert", "fill_reference.frag", "light_clusters.comp"};


// The sun's cascades, or none: at night, with the sun below the horizon (the moon is no shadow
// caster here), in the fill reference and when a module's mode shades nothing (terminal ids).
ShadowCascades frameShadowCascades(const Camera& camera, const FrameOptions& options,
                                   const gpu::FrameUniforms& uniforms, bool no_shadows) {
  const bool sun_up = options.atmosphere ? options.atmosphere->sun_direction.z > 0.0f
                                         : options.night < 1.0f && options.sun_direction.z > 0.0f;
  if (!sun_up || no_shadows || (options.fill_reference && options.prepass))
    return {};
  ShadowOptions shadows = options.shadows;
  shadows.map_size = shadowMapSize(shadows, options.width, options.height);
  return computeShadowCascades(camera, double(options.width) / double(options.height),
                               glm::dvec3(glm::vec3(uniforms.sun_direction)), shadows);
}

// The sky behind everything: the haze colour, so distant geometry fades into it seamlessly.
VkClearValue skyClear(const glm::vec4& haze) {
  VkClearValue clear{};
  clear.color = {{haze.r, haze.g, haze.b, 1.0f}};
  return clear;
}

}  // namespace

gpu::FrameUniforms makeFrameUniforms(const Camera& camera, const FrameOptions& options) {
  gpu::FrameUniforms uniforms{};
  const double aspect = double(options.width) / double(options.height);
  uniforms.view_proj = viewProjection(camera, aspect);
  uniforms.camera_position = glm::vec4(glm::vec3(camera.position), 1.0f);
  glm::vec3 sun = options.sun_direction;
  sun = glm::length(sun) > 0.0f ? glm::normalize(sun) : glm::vec3(0, 0, 1);
  uniforms.sun_direction = glm::vec4(sun, 0.0f);
  // Night: the sun gone, a dim blue sky light, a dark blue sky and haze.
  const float night = std::clamp(options.night, 0.0f, 1.0f);
  uniforms.sun_colour = glm::vec4(kSunColour * (1.0f - night), 0.0f);
  uniforms.sky_colour = glm::vec4(glm::mix(kAmbientSky, glm::vec3(0.020f, 0.025f, 0.045f), night), 0.0f);
  uniforms.ground_colour =
      glm::vec4(glm::mix(kAmbientGround, glm::vec3(0.012f, 0.010f, 0.010f), night), 0.0f);
  uniforms.haze_colour =
      glm::vec4(glm::mix(kSkyColour, glm::vec3(0.010f, 0.014f, 0.030f), night), kHazePerMetre);
  setClusterUniforms(uniforms, camera, aspect, options.clusters);
  uniforms.viewport = glm::vec4(float(options.width), float(options.height),
                                1.0f / float(options.width), 1.0f / float(options.height));
  uniforms.flags =
      glm::uvec4(options.pipeline_statistics ? gpu::kFrameFlagCountFragments : 0u,
                 glm::floatBitsToUint(options.local_hour), glm::floatBitsToUint(night), 0);
  uniforms.weather = glm::vec4(0, 0, 0, 1);
  if (options.atmosphere) applyAtmosphere(uniforms, frameAtmosphere(camera, *options.atmosphere));
  return uniforms;
}

FramePipeline::FramePipeline(const Device& device, MemoryAllocator& allocator, StagingRing& staging)
    : device_(device),
      allocator_(allocator),
      staging_(staging),
      gpu_{device, allocator, staging, VK_NULL_HANDLE, VK_NULL_HANDLE, {}, kColorFormat, kDepthFormat} {
  VkDevice vk = device.device;

  // The frame set as the shaders that bind it declare it: every graphics shader's set 0 and
  // the light cluster build's (grammar facade shaders composed at run time include the same
  // shared headers as facade_flat.frag).
  frame_set_bindings_ = reflectShaders(kFrameSetShaders).sets.at(gpu::kFrameSet);
  frame_set_layout_ = createSetLayout(vk, frame_set_bindings_);

  VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout_info.setLayoutCount = 1;
  layout_info.pSetLayouts = &frame_set_layout_;
  VK_CHECK(vkCreatePipelineLayout(vk, &layout_info, nullptr, &frame_layout_));
  gpu_.frame_set_layout = frame_set_layout_;
  gpu_.frame_layout = frame_layout_;
  gpu_.frame_set_bindings = frame_set_bindings_;

  DescriptorSets frame_sets = allocateDescriptorSets(vk, frame_set_layout_, frame_set_bindings_, 1);
  descriptor_pool_ = frame_sets.pool;
  frame_set_ = frame_sets.sets[0];

  uniforms_ = createBuffer(allocator_, sizeof(gpu::FrameUniforms),
                           VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUsage::Upload);
  counters_ = createBuffer(allocator_, sizeof(gpu::FrameCounters),
                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                               VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                           MemoryUsage::DeviceLocal);
  counters_readback_ = createBuffer(allocator_, sizeof(gpu::FrameCounters),
                                    VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback);
  writeBufferDescriptor(vk, frame_set_, frame_set_bindings_, gpu::kFrameUniformsBinding,
                        uniforms_.buffer, sizeof(gpu::FrameUniforms));
  writeBufferDescriptor(vk, frame_set_, frame_set_bindings_, gpu::kFrameCountersBinding,
                        counters_.buffer, sizeof(gpu::FrameCounters));
  lights_ = std::make_unique<LightClusters>(device, allocator_, frame_layout_);
  lights_->updateDescriptors(frame_set_, true);
  shadows_ = std::make_unique<ShadowMaps>(device, allocator_, frame_set_layout_, frame_set_bindings_,
                                          frame_layout_);

  VkCommandPoolCreateInfo command_pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  command_pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  command_pool.queueFamilyIndex = device.queue_family;
  VK_CHECK(vkCreateCommandPool(vk, &command_pool, nullptr, &command_pool_));
  VkCommandBufferAllocateInfo command_buffer{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  command_buffer.commandPool = command_pool_;
  command_buffer.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  command_buffer.commandBufferCount = 1;
  VK_CHECK(vkAllocateCommandBuffers(vk, &command_buffer, &command_buffer_));

  VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VK_CHECK(vkCreateFence(vk, &fence, nullptr, &fence_));

  timestamps_ = createTimestampQueries(device, kMaxTimedPasses);
  color_id_ = graph_.resource("targets.color");
  depth_id_ = graph_.resource("targets.depth");
  targets_readback_id_ = graph_.resource("targets.readback");
  shadow_map_id_ = graph_.resource("shadow.map");
  light_lists_id_ = graph_.resource("lights.lists");
  lights_readback_id_ = graph_.resource("lights.readback");
  cull_draws_id_ = graph_.resource("cull.draws");
  counters_id_ = graph_.resource("frame.counters");
  counters_readback_id_ = graph_.resource("frame.counters_readback");
  statistics_ = createStatisticsQueries(vk, 2);

  GraphicsPipelineDesc anchor;
  anchor.vertex = createShaderModule(vk, "mesh.vert");
  anchor.layout = frame_layout_;
  anchor.vertex_input = cityVertexInput();
  anchor.depth_format = kDepthFormat;
  query_anchor_pipeline_ = createGraphicsPipeline(vk, anchor);
  vkDestroyShaderModule(vk, anchor.vertex, nullptr);

  GraphicsPipelineDesc fill;
  fill.vertex = createShaderModule(vk, "fill_reference.vert");
  fill.fragment = createShaderModule(vk, "fill_reference.frag");
  fill.layout = frame_layout_;
  fill.cull_mode = VK_CULL_MODE_NONE;
  fill.color_format = kColorFormat;
  fill.depth_format = kDepthFormat;
  fill.depth_compare = VK_COMPARE_OP_ALWAYS;
  fill.depth_write = false;
  fill_reference_pipeline_ = createGraphicsPipeline(vk, fill);
  vkDestroyShaderModule(vk, fill.vertex, nullptr);
  vkDestroyShaderModule(vk, fill.fragment, nullptr);
}

FramePipeline::~FramePipeline() {
  VkDevice vk = device_.device;
  // Frames are synchronous; uploads for modules may still be in flight.
  waitStaging(staging_, flushStaging(staging_));
  modules_.clear();
  lights_.reset();
  shadows_.reset();
  destroyRenderTargets(allocator_, targets_);
  destroyTimestampQueries(vk, timestamps_);
  destroyStatisticsQueries(vk, statistics_);
  vkDestroyPipeline(vk, query_anchor_pipeline_, nullptr);
  vkDestroyPipeline(vk, fill_reference_pipeline_, nullptr);
  vkDestroyFence(vk, fence_, nullptr);
  vkDestroyCommandPool(vk, command_pool_, nullptr);
  destroyBuffer(allocator_, uniforms_);
  destroyBuffer(allocator_, counters_);
  destroyBuffer(allocator_, counters_readback_);
  vkDestroyDescriptorPool(vk, descriptor_pool_, nullptr);
  vkDestroyPipelineLayout(vk, frame_layout_, nullptr);
  vkDestroyDescriptorSetLayout(vk, frame_set_layout_, nullptr);
}

void FramePipeline::addModule(std::unique_ptr<RenderModule> module) {
  const std::string_view name = module->name();
  setModule(engineModule(name), std::move(module));
}

void FramePipeline::replaceModule(std::string_view name, std::unique_ptr<RenderModule> module) {
  setModule(engineModule(name), std::move(module));
}

RenderModule* FramePipeline::findModule(std::string_view name) {
  auto it = std::find_if(modules_.begin(), modules_.end(),
                         [&](const auto& m) { return name == m->name(); });
  return it == modules_.end() ? nullptr : it->get();
}

void FramePipeline::setModule(const ModuleRegistration& registration,
                              std::unique_ptr<RenderModule> module) {
  auto it = std::find_if(modules_.begin(), modules_.end(),
                         [&](const auto& m) { return registration.name == m->name(); });
  if (it == modules_.end()) {
    if (!module) return;
    // After every module of a lower or equal draw order: equal orders keep their arrival.
    const auto at = std::upper_bound(draw_orders_.begin(), draw_orders_.end(),
                                     registration.draw_order) - draw_orders_.begin();
    draw_orders_.insert(draw_orders_.begin() + at, registration.draw_order);
    modules_.insert(modules_.begin() + at, std::move(module));
    return;
  }
  // The old module's buffers may still be the destination of staged copies.
  waitStaging(staging_, flushStaging(staging_));
  if (module) {
    *it = std::move(module);
  } else {
    draw_orders_.erase(draw_orders_.begin() + (it - modules_.begin()));
    modules_.erase(it);
  }
}

void FramePipeline::clearModules() {
  // The modules' buffers may still be the destination of staged copies.
  waitStaging(staging_, flushStaging(staging_));
  modules_.clear();
  draw_orders_.clear();
}

void FramePipeline::ensureTargets(VkExtent2D extent) {
  if (targets_.extent.width == extent.width && targets_.extent.height == extent.height) return;
  destroyRenderTargets(allocator_, targets_);  // no frame in flight between render() calls
  const MemoryKindScope kind(allocator_, MemoryKind::Targets);
  targets_ = createRenderTargets(allocator_, extent);
  graph_.bindImage(color_id_, targets_.color.image, wholeImage(VK_IMAGE_ASPECT_COLOR_BIT), true);
  graph_.bindImage(depth_id_, targets_.depth.image, wholeImage(VK_IMAGE_ASPECT_DEPTH_BIT), true);
}

void FramePipeline::recordPass(VkCommandBuffer command_buffer, PassKind kind, bool clear_depth) {
  const bool depth_only = kind == PassKind::DepthPrepass;
  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = targets_.color.view;
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = kind == PassKind::Detail ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.clearValue = skyClear(sky_);

  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = targets_.depth.view;
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = clear_depth ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;  // read back for covered_pixels
  depth.clearValue.depthStencil = {kDepthClear, 0};

  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, targets_.extent};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = depth_only ? 0 : 1;
  rendering.pColorAttachments = &color;
  rendering.pDepthAttachment = &depth;
  vkCmdBeginRendering(command_buffer, &rendering);

  const VkViewport viewport{0, 0, float(targets_.extent.width), float(targets_.extent.height),
                            0, 1};
  const VkRect2D scissor{{0, 0}, targets_.extent};
  vkCmdSetViewport(command_buffer, 0, 1, &viewport);
  vkCmdSetScissor(command_buffer, 0, 1, &scissor);

  PassContext pass{command_buffer, kind};
  const auto in = [](const std::unique_ptr<RenderModule>& module, uint32_t bit) {
    return (module->passes() & bit) != 0;
  };
  if (depth_only) {
    for (auto& module : modules_)
      if (in(module, kPassDepth)) module->depth(pass);
  } else if (kind == PassKind::Detail) {
    for (auto& module : modules_)
      if (in(module, kPassDetail)) module->detail(pass);
  } else if (fill_reference_frame_) {
    vkCmdBindPipeline(command_buffer, VK_PIPELINE_BIND_POINT_GRAPHICS, fill_reference_pipeline_);
    vkCmdDraw(command_buffer, 3, 1, 0, 0);
  } else {
    for (auto& module : modules_)
      if (in(module, kPassColor)) module->color(pass);
    for (auto& module : modules_)
      if (in(module, kPassTransparent)) module->transparent(pass);
  }
  vkCmdEndRendering(command_buffer);
}

std::vector<ResourceUse> FramePipeline::moduleUses(uint32_t pass, const FrameContext& frame,
                                                   std::vector<ResourceUse> uses) {
  FrameUses out(graph_, uses);
  for (const auto& module : modules_)
    if ((module->passes() & pass) || pass == kPassPrepare) module->declareUses(pass, frame, out);
  return uses;
}

void FramePipeline::recordFrame(VkCommandBuffer command_buffer, const Camera& camera,
                                const FrameOptions& options, const gpu::FrameUniforms& uniforms) {
  resetTimestamps(command_buffer, timestamps_);
  fill_reference_frame_ = options.fill_reference && options.prepass;
  if (options.pipeline_statistics) resetStatistics(command_buffer, statistics_);
  const uint32_t total = beginTimestamp(command_buffer, timestamps_, "total");

  sky_ = glm::vec4(tonemap(glm::vec3(uniforms.haze_colour)), 1.0f);  // as the shaders map it
  FrameContext frame{command_buffer, uniforms, camera, options};
  const auto has = [&](uint32_t bit) {
    return std::any_of(modules_.begin(), modules_.end(),
                       [&](const auto& m) { return (m->passes() & bit) != 0; });
  };
  // The images were bound where they are (re)created: ensureTargets, shadows_->ensure.
  graph_.beginFrame();

  // First part: what the modules decide per frame (their passes() may follow the options).
  graph_.addPass("prepare", moduleUses(kPassPrepare, frame, {}), [&](VkCommandBuffer) {
    for (auto& module : modules_) module->prepare(frame);
  });
  if (options.cull)
    graph_.addPass("cull", moduleUses(kPassCull, frame, {{cull_draws_id_, Access::ComputeWrite}}),
                   [&](VkCommandBuffer) {
                     for (auto& module : modules_)
                       if (module->passes() & kPassCull) module->cull(frame);
                   });
  graph_.execute(command_buffer, &timestamps_);

  // Light lists for this view before any colour shader reads them; brute force and off read
  // no lists, so they skip the pass.
  const bool clustered = options.lights == LightMode::Clustered;
  if (clustered)
    graph_.addPass(
        "clusters", {{light_lists_id_, Access::TransferWrite}, {light_lists_id_, Access::ComputeWrite}},
        [&](VkCommandBuffer cb) { lights_->recordBuild(cb, frame_set_, uniforms.lights.x); },
        "clusters");

  // The sun's depth before anything samples it; every module's depth() per cascade.
  const ShadowCascades cascades =
      frameShadowCascades(camera, options, uniforms, frame_requests_.no_shadows);
  const float cloud = options.atmosphere ? options.atmosphere->weather.cloud_cover : 0.0f;
  if (cascades.count > 0) {
    graph_.addPass("shadows",
                   moduleUses(kPassShadow, frame, {{shadow_map_id_, Access::DepthWrite, true}}),
                   [&, cloud](VkCommandBuffer cb) {
                     shadows_->record(cb, modules_, uniforms, cascades, cloud, options.cull);
                   },
                   "shadows");
  } else {
    shadows_->record(command_buffer, modules_, uniforms, cascades, cloud, options.cull);
  }

  const bool statistics = options.pipeline_statistics;
  if (statistics)
    graph_.addPass("clear counters", {{counters_id_, Access::TransferWrite}},
                   [&](VkCommandBuffer cb) {
                     vkCmdFillBuffer(cb, counters_.buffer, 0, VK_WHOLE_SIZE, 0);
                   });

  const auto bindFrame = [&](VkCommandBuffer cb) {
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, frame_layout_, gpu::kFrameSet, 1,
                            &frame_set_, 0, nullptr);
    // lavapipe (Mesa 22.3) flushes graphics state in vkCmdBeginQuery and crashes when no
    // graphics pipeline was bound yet; any pipeline will do, the modules bind their own.
    if (statistics)
      vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, query_anchor_pipeline_);
  };
  std::vector<ResourceUse> drawn;  // what every camera pass reads
  if (options.cull) drawn.push_back({cull_draws_id_, Access::IndirectRead});

  if (options.prepass) {
    std::vector<ResourceUse> uses = drawn;
    uses.push_back({depth_id_, Access::DepthWrite, true});
    graph_.addPass("depth", moduleUses(kPassDepth, frame, uses),
                   [&](VkCommandBuffer cb) {
                     bindFrame(cb);
                     if (statistics) beginStatistics(cb, statistics_, kDepthStatistics);
                     recordPass(cb, PassKind::DepthPrepass, true);
                     if (statistics) endStatistics(cb, statistics_, kDepthStatistics);
                   },
                   "depth");
  }

  {
    std::vector<ResourceUse> uses = drawn;
    uses.push_back({color_id_, Access::ColorWrite, true});
    uses.push_back(options.prepass ? ResourceUse{depth_id_, Access::DepthRead}
                                   : ResourceUse{depth_id_, Access::DepthWrite, true});
    uses.push_back({shadow_map_id_, Access::Sampled});
    if (clustered) uses.push_back({light_lists_id_, Access::FragmentRead});
    if (statistics) uses.push_back({counters_id_, Access::FragmentWrite});
    uses = moduleUses(kPassTransparent, frame, moduleUses(kPassColor, frame, uses));
    graph_.addPass("color", std::move(uses),
                   [&](VkCommandBuffer cb) {
                     bindFrame(cb);
                     if (statistics) beginStatistics(cb, statistics_, kColorStatistics);
                     recordPass(cb, options.prepass ? PassKind::ColorAfterPrepass : PassKind::ColorOnly,
                                !options.prepass);
                     if (statistics) endStatistics(cb, statistics_, kColorStatistics);
                   },
                   "color");
  }

  if (!fill_reference_frame_ && has(kPassDetail)) {
    graph_.addPass("after color", moduleUses(kPassAfterColor, frame, {}),
                   [&](VkCommandBuffer) {
                     for (auto& module : modules_)
                       if (module->passes() & kPassAfterColor) module->afterColor(frame);
                   },
                   "detail");
    std::vector<ResourceUse> uses = {{color_id_, Access::ColorWrite}, {depth_id_, Access::DepthWrite}};
    if (statistics) uses.push_back({counters_id_, Access::FragmentWrite});
    if (clustered) uses.push_back({light_lists_id_, Access::FragmentRead});
    uses.push_back({shadow_map_id_, Access::Sampled});
    graph_.addPass("detail", moduleUses(kPassDetail, frame, uses),
                   [&](VkCommandBuffer cb) {
                     bindFrame(cb);
                     recordPass(cb, PassKind::Detail, false);
                   },
                   "detail");
  }

  std::vector<ResourceUse> host;  // what the host reads after the fence
  if (statistics) {
    graph_.addPass("read counters",
                   {{counters_id_, Access::TransferRead}, {counters_readback_id_, Access::TransferWrite}},
                   [&](VkCommandBuffer cb) {
                     const VkBufferCopy region{0, 0, sizeof(gpu::FrameCounters)};
                     vkCmdCopyBuffer(cb, counters_.buffer, counters_readback_.buffer, 1, &region);
                   });
    host.push_back({counters_readback_id_, Access::HostRead});
  }
  if (options.read_clusters) {
    graph_.addPass("read clusters",
                   {{light_lists_id_, Access::TransferRead}, {lights_readback_id_, Access::TransferWrite}},
                   [&](VkCommandBuffer cb) { lights_->recordReadback(cb); });
    host.push_back({lights_readback_id_, Access::HostRead});
  }
  graph_.addPass("readback",
                 {{color_id_, Access::TransferRead},
                  {depth_id_, Access::TransferRead},
                  {targets_readback_id_, Access::TransferWrite}},
                 [&](VkCommandBuffer cb) { recordReadback(cb, targets_); });
  host.push_back({targets_readback_id_, Access::HostRead});
  // Buffers share global barriers, so this also makes the modules' own readback copies
  // (cull counts, detail request headers) host-visible.
  graph_.addPass("host", std::move(host), {});
  graph_.execute(command_buffer, &timestamps_);
  endTimestamp(command_buffer, timestamps_, total);
}

FrameResult FramePipeline::render(const Camera& camera, const FrameOptions& options) {
  ENGINE_REQUIRE(options.width >= 1 && options.height >= 1 && options.width <= kMaxExtent &&
                     options.height <= kMaxExtent,
                 "FramePipeline::render: width and height must be in [1, 16384]");
  VkDevice vk = device_.device;
  for (const auto& module : modules_) module->update();
  ensureTargets({options.width, options.height});

  gpu::FrameUniforms uniforms = makeFrameUniforms(camera, options);
  frame_requests_ = {};
  for (const auto& module : modules_) module->frameRequests(options, frame_requests_);
  uniforms.flags.x |= frame_requests_.uniform_flags;
  lights_->ensureGrid(options.clusters);
  const uint32_t lights_on =
      options.lights == LightMode::Off
          ? 0
          : lights_->select(std::clamp(options.night, 0.0f, 1.0f), options.local_hour, options.weekday);
  lights_->updateDescriptors(frame_set_);
  ShadowOptions shadows = options.shadows;
  shadows.map_size = shadowMapSize(shadows, options.width, options.height);
  if (shadows_->ensure(shadows)) {
    shadows_->updateDescriptors(frame_set_);
    graph_.bindImage(shadow_map_id_, shadows_->image(), shadows_->range(), true);
  }
  shadows_->copyFrameBindings(frame_set_);
  uniforms.lights = glm::uvec4(lights_on,
                               options.lights == LightMode::Clustered ? gpu::kLightModeClustered
                               : options.lights == LightMode::Brute   ? gpu::kLightModeBrute
                                                                      : gpu::kLightModeOff,
                               0, 0);
  std::memcpy(uniforms_.data, &uniforms, sizeof(uniforms));

  VK_CHECK(vkResetCommandBuffer(command_buffer_, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(command_buffer_, &begin));
  recordFrame(command_buffer_, camera, options, uniforms);
  VK_CHECK(vkEndCommandBuffer(command_buffer_));

  // The GPU, not the host, waits for the uploads: the semaphore orders them before any read.
  const uint64_t uploads = flushStaging(staging_);
  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = staging_.timeline;
  wait.value = uploads;
  wait.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkCommandBufferSubmitInfo command_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  command_info.commandBuffer = command_buffer_;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.waitSemaphoreInfoCount = uploads > 0 ? 1 : 0;
  submit.pWaitSemaphoreInfos = &wait;
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &command_info;
  VK_CHECK(vkQueueSubmit2(device_.queue, 1, &submit, fence_));
  VK_CHECK(vkWaitForFences(vk, 1, &fence_, VK_TRUE, UINT64_MAX));
  VK_CHECK(vkResetFences(vk, 1, &fence_));

  FrameResult result;
  result.width = options.width;
  result.height = options.height;
  const size_t pixels = size_t(options.width) * options.height;
  const auto* rgba = static_cast<const uint8_t*>(targets_.color_readback.data);
  result.rgba.assign(rgba, rgba + pixels * 4);
  const auto* depth = static_cast<const float*>(targets_.depth_readback.data);
  result.covered_pixels =
      uint64_t(std::count_if(depth, depth + pixels, [](float d) { return d != kDepthClear; }));

  for (const auto& module : modules_) module->reportCulling(result.culling);
  result.lights_on = lights_on;
  if (options.read_clusters && options.lights == LightMode::Clustered) result.clusters = lights_->readback();
  result.timings = readTimestamps(vk, timestamps_);
  // "total" was begun first but reads best last: depth, color, total.
  if (!result.timings.empty())
    std::rotate(result.timings.begin(), result.timings.begin() + 1, result.timings.end());

  if (options.pipeline_statistics) {
    // Without a prepass the depth query was reset but never begun: its result would never come.
    if (options.prepass)
      result.depth_fragment_invocations = readStatistics(vk, statistics_, kDepthStatistics, 1)[0];
    result.color_fragment_invocations = readStatistics(vk, statistics_, kColorStatistics, 1)[0];
    const auto* counters = static_cast<const gpu::FrameCounters*>(counters_readback_.data);
    result.color_shaded_fragments = counters->shaded_fragments;
  }
  // The counters' figures are only written when pipeline_statistics; modules know it.
  const auto* counters = static_cast<const gpu::FrameCounters*>(counters_readback_.data);
  for (const auto& module : modules_) module->reportStatistics(*counters, options, result.statistics);
  return result;
}

}  // namespace polis
