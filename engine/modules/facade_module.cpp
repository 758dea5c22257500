#include "engine/modules/facade_module.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <optional>

#include "engine/device.hpp"
#include "engine/fatal.hpp"
#include "engine/frustum.hpp"
#include "engine/gpu_cull.hpp"
#include "engine/modules/facade_detail.hpp"
#include "shaders/shared/facade_detail.h"
#include "engine/retired_pieces.hpp"
#include "engine/shader_reflection.hpp"
#include "engine/staging.hpp"
#include "engine/vk_check.hpp"

namespace polis {
namespace {

constexpr uint32_t kVerticesPerWall = 6;
constexpr uint32_t kVerticesPerProxy = 30;  // five faces of the slab in front of the wall
// Wall bounds grow by this much before the GPU's float frustum test.
constexpr float kBoundsMarginM = 0.25f;
constexpr uint32_t kInstanceWords = sizeof(gpu::FacadeInstance) / 4;
static_assert(kInstanceWords <= gpu::kCullMaxPayloadWords);

// Walls are drawn bin by bin in the grammar colour pass (a bin: the walls of one specialized
// grammar pipeline; WallsInput).
constexpr uint32_t kMaxBins = gpu::kCullMaxBins;

struct ProxyParameters {
  float depth_m;
  float lod_m;
};

VertexInput facadeVertexInput() {
  VertexInput input;
  input.bindings.push_back(
      {gpu::kFacadeBinding, sizeof(gpu::FacadeInstance), VK_VERTEX_INPUT_RATE_INSTANCE});
  input.attributes = {
      {gpu::kFacadeStartLocation, gpu::kFacadeBinding, VK_FORMAT_R32G32B32A32_SFLOAT,
       offsetof(gpu::FacadeInstance, start)},
      {gpu::kFacadeEndLocation, gpu::kFacadeBinding, VK_FORMAT_R32G32B32A32_SFLOAT,
       offsetof(gpu::FacadeInstance, end)},
      {gpu::kFacadeColourLocation, gpu::kFacadeBinding, VK_FORMAT_R32G32B32A32_SFLOAT,
       offsetof(gpu::FacadeInstance, colour)},
      {gpu::kFacadeIdsLocation, gpu::kFacadeBinding, VK_FORMAT_R32G32B32A32_UINT,
       offsetof(gpu::FacadeInstance, ids)},
      {gpu::kFacadeEntrancesLocation, gpu::kFacadeBinding, VK_FORMAT_R32G32B32A32_SFLOAT,
       offsetof(gpu::FacadeInstance, entrances)},
  };
  return input;
}

struct WallBox {
  glm::vec3 lo{0}, hi{0};
};

// Consecutive walls (a few buildings, in file order) and their bounds: the proxy selection
// rejects whole runs beyond the protruding assets' reach before looking at their walls.
struct WallRun {
  uint32_t first = 0, count = 0;
  WallBox box;
};
constexpr uint32_t kWallsPerRun = 8;

// Every corner of the box inside every plane: nothing of it leaves the image.
bool whollyInside(const Frustum& frustum, glm::vec3 lo, glm::vec3 hi) {
  for (const glm::dvec4& plane : frustum.planes)
    for (int k = 0; k < 8; ++k) {
      const glm::dvec3 corner(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z);
      if (glm::dot(glm::dvec3(plane), corner) + plane.w < 0) return false;
    }
  return true;
}

struct Piece {
  Buffer instances;
  std::vector<WallBox> walls;  // each wall's bounds, for the proxies' selection on the CPU
  std::vector<WallRun> runs;
  CullBatch cull;  // one object per wall; its output: the visible walls' instances, in order
  uint32_t count = 0;
  // Walls are sorted by bin: bin b is instances [bin_first[b], bin_first[b + 1]).
  std::array<uint32_t, kMaxBins + 1> bin_first{};
  uint32_t bin_count = 1;
  WallBox box;  // every wall's, for the shadow cascades' piece test
  std::optional<uint64_t> key;  // keyed pieces only (setPiece)
  uint64_t staged_value = 0;    // staging timeline value that completes its copy
};

class FacadeWallsImpl final : public FacadeWalls {
 public:
  explicit FacadeWallsImpl(GpuContext& gpu)
      : gpu_(gpu), detail_(std::make_unique<FacadeDetail>(gpu)),
        cull_pipeline_(createCullPipeline(gpu.device.device)) {
    // Set 0 frame (compatible with the frame layout, so binding set 1 keeps it), set 1 the
    // detail requests.
    const VkDescriptorSetLayout sets[] = {gpu.frame_set_layout, detail_->colorSetLayout()};
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = 2;
    info.pSetLayouts = sets;
    VK_CHECK(vkCreatePipelineLayout(gpu.device.device, &info, nullptr, &layout_));
    buildFlatPipelines();
  }

  ~FacadeWallsImpl() override {
    for (Piece& piece : pieces_) destroyPiece(piece);
    retired_.destroyAll([&](Piece& piece) { destroyPiece(piece); });
    destroyBuffer(gpu_.allocator, proxy_walls_);
    destroyPassPipelines(gpu_.device.device, pipelines_);
    destroyGrammarPipelines();
    destroyCullPipeline(gpu_.device.device, cull_pipeline_);
    if (proxy_pipeline_) vkDestroyPipeline(gpu_.device.device, proxy_pipeline_, nullptr);
    vkDestroyPipelineLayout(gpu_.device.device, layout_, nullptr);
  }

  const char* name() const override { return "facades"; }

  void append(const WallsInput& walls) override {
    if (walls.walls.empty()) return;
    pieces_.push_back(upload(walls));
    count_ += pieces_.back().count;
  }

  void setPiece(uint64_t key, const WallsInput& walls) override {
    removePiece(key);  // keeps no place: walls draw after the prepass wrote depth, in any order
    if (walls.walls.empty()) return;
    pieces_.push_back(upload(walls));
    pieces_.back().key = key;
    count_ += pieces_.back().count;
  }

  void removePiece(uint64_t key) override {
    collectRetired();
    auto it = std::find_if(pieces_.begin(), pieces_.end(),
                           [&](const Piece& p) { return p.key == key; });
    if (it == pieces_.end()) return;
    count_ -= it->count;
    retired_.add(*it);
    pieces_.erase(it);
  }

  // A frame has waited for the uploads staged before it: most retired buffers can go.
  // Walls are culled once per frame: the prepass and the colour pass draw the same compacted
  // instances through the same facade.vert, so their depth is bit-identical.
  void prepare(FrameContext& frame) override {
    collectRetired();
    const FacadeFrameOptions& options = frame.options.modules.get<FacadeFrameOptions>();
    proxies_this_frame_ = options.detail_proxies;
    grammar_this_frame_ = options.grammars;
    eye_ = glm::vec3(frame.camera.position);
    frustum_ = frustumFromViewProjection(frame.uniforms.view_proj);
    if (drawsDetail()) detail_->clearRequests(frame.command_buffer);
    proxy_count_ = 0;
    if (proxies_this_frame_ && proxy_pipeline_ && drawsDetail()) gatherProxies(frame.command_buffer);
    culled_ = frame.options.cull;
  }

  void cull(FrameContext& frame) override {
    std::vector<const CullBatch*> batches;
    for (const Piece& piece : pieces_) batches.push_back(&piece.cull);
    recordCull(frame.command_buffer, cull_pipeline_, batches,
               cullView(frame.uniforms.view_proj, frame.camera.position));
  }

  void reportCulling(std::vector<CullCount>& counts) const override {
    CullCount count{"walls"};
    for (const Piece& piece : pieces_) {
      count.total += piece.count;
      count.drawn += culled_ ? readCullCounts(piece.cull).x : piece.count;
    }
    count.drawn_per_level[0] = count.drawn;
    counts.push_back(count);
  }

  void frameRequests(const FrameOptions& frame, FrameRequests& requests) const override {
    if (!frame.modules.get<FacadeFrameOptions>().terminal_ids) return;
    requests.uniform_flags |= gpu::kFrameFlagFacadeTerminals;
    requests.no_shadows = true;  // ids, not light: nothing may darken the comparison
  }

  uint32_t passes() const override {
    return kOpaquePasses | kPassCull | (drawsDetail() ? kPassAfterColor | kPassDetail : 0u);
  }

  // The requests the colour shaders write for detail cells, compacted after the colour pass
  // into the detail draws; the proxies' walls, copied in prepare for the colour pass.
  void declareUses(uint32_t pass, const FrameContext& frame, FrameUses& uses) const override {
    const FacadeFrameOptions& options = frame.options.modules.get<FacadeFrameOptions>();
    const bool detail = grammar_ && options.grammars && detail_->hasAssets();
    if (!detail) return;
    switch (pass) {
      case kPassPrepare:
        uses.add("facade.requests", Access::TransferWrite);
        if (options.detail_proxies && proxy_pipeline_)
          uses.add("facade.proxies", Access::TransferWrite);
        break;
      case kPassColor:
        uses.add("facade.requests", Access::FragmentWrite);
        uses.add("facade.proxies", Access::VertexRead);
        break;
      case kPassAfterColor:
        uses.add("facade.requests", Access::ComputeWrite);
        uses.add("facade.detail_draws", Access::ComputeWrite);
        break;
      case kPassDetail:
        uses.add("facade.detail_draws", Access::IndirectRead);
        break;
      default:
        break;
    }
  }

  // Geometry that exists only where the colour pass found it visible (Krecklau et al. 2013).
  bool drawsDetail() const {
    return grammar_ && grammar_this_frame_ && detail_->hasAssets();
  }
  void afterColor(FrameContext& frame) override {
    if (drawsDetail()) detail_->compact(frame.command_buffer);
  }
  void detail(PassContext& pass) override {
    if (drawsDetail()) detail_->draw(pass.command_buffer);
  }
  void setSignAtlas(const ImageRgba8& atlas) override { detail_->setSignAtlas(atlas); }

  void setDetailAssets(std::span<const DetailMesh* const> assets) override {
    detail_->setAssets(assets);
  }
  std::vector<uint8_t> bakedDetailAsset(uint32_t id) override { return detail_->bakedAsset(id); }
  void reportStatistics(const gpu::FrameCounters& counters, const FrameOptions& options,
                        std::vector<ModuleStatistic>& out) const override {
    if (options.pipeline_statistics) {
      out.push_back({std::string(kFacadeEvaluations), counters.facade_evaluations});
      out.push_back({std::string(kFacadeProxyFragments), counters.proxy_fragments});
      out.push_back({std::string(kFacadeProxyEvaluations), counters.proxy_evaluations});
    }
    out.push_back({std::string(kFacadeDetailInstances), lastDetailInstances()});
  }

  uint32_t lastDetailInstances() const override {
    return drawsDetail() ? std::min(detail_->lastRequestCount(), gpu::kDetailMaxInstances) : 0;
  }

 private:
  void collectRetired() {
    retired_.collect(gpu_.staging, [&](Piece& piece) { destroyPiece(piece); });
  }

  Piece upload(const WallsInput& input) {
    const std::span<const gpu::FacadeInstance> walls = input.walls;
    ENGINE_REQUIRE(input.bin_count >= 1 && input.bin_count <= kMaxBins &&
                       (input.bins.empty() || input.bins.size() == walls.size()),
                   "FacadeWalls: bin_count in [1, kCullMaxBins], a bin per wall or none");
    auto binOf = [&](uint32_t i) {
      return input.bins.empty() ? 0u : std::min<uint32_t>(input.bins[i], input.bin_count - 1);
    };
    std::vector<uint32_t> order(walls.size());
    for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](uint32_t a, uint32_t b) { return binOf(a) < binOf(b); });
    Piece piece;
    piece.bin_count = input.bin_count;
    std::vector<gpu::FacadeInstance> instances;
    std::vector<gpu::CullObject> bounds;
    instances.reserve(walls.size());
    bounds.reserve(walls.size());
    for (uint32_t i : order) {
      const gpu::FacadeInstance& wall = walls[i];
      const uint32_t bin = binOf(i);
      ++piece.bin_first[bin + 1];
      instances.push_back(wall);
      const glm::vec3 start_base = wallStartBase(wall), end_top = wallEndTop(wall);
      const glm::vec3 lo = glm::min(start_base, end_top) - glm::vec3(kBoundsMarginM);
      const glm::vec3 hi = glm::max(start_base, end_top) + glm::vec3(kBoundsMarginM);
      bounds.push_back({glm::vec4(lo, static_cast<float>(bin)), glm::vec4(hi, 0)});
    }
    for (uint32_t b = 0; b < kMaxBins; ++b) piece.bin_first[b + 1] += piece.bin_first[b];
    piece.count = static_cast<uint32_t>(instances.size());
    piece.walls.reserve(piece.count);
    for (const gpu::CullObject& b : bounds) piece.walls.push_back({glm::vec3(b.lo), glm::vec3(b.hi)});
    if (!piece.walls.empty()) piece.box = piece.walls.front();
    for (uint32_t first = 0; first < piece.count; first += kWallsPerRun) {
      WallRun run{first, std::min(kWallsPerRun, piece.count - first), piece.walls[first]};
      for (uint32_t i = first; i < first + run.count; ++i) {
        run.box.lo = glm::min(run.box.lo, piece.walls[i].lo);
        run.box.hi = glm::max(run.box.hi, piece.walls[i].hi);
      }
      piece.runs.push_back(run);
      piece.box.lo = glm::min(piece.box.lo, run.box.lo);
      piece.box.hi = glm::max(piece.box.hi, run.box.hi);
    }
    const VkDeviceSize bytes = instances.size() * sizeof(gpu::FacadeInstance);
    // Storage too: the cull pass copies the visible walls' instances out of it; the proxies'
    // selection copies from it.
    piece.instances = createBuffer(gpu_.allocator, bytes,
                                   VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                       VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
                                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                   MemoryUsage::DeviceLocal);
    stageBufferUpload(gpu_.staging, piece.instances.buffer, 0, instances.data(), bytes);
    // One VkDrawIndirectCommand: six vertices per wall, the instance count from the pass.
    const uint32_t command[] = {kVerticesPerWall, 0, 0, 0, 0};
    CullBatchDesc desc;
    desc.objects = bounds;
    desc.payload_words = kInstanceWords;
    desc.mode = gpu::kCullModeInstances;
    desc.command_templates = command;
    desc.source = piece.instances.buffer;
    desc.output_usage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
    desc.bins = piece.bin_count;
    try {
      piece.cull = createCullBatch(gpu_, cull_pipeline_, desc);
    } catch (const GpuMemoryExhausted&) {
      waitStaging(gpu_.staging, flushStaging(gpu_.staging));  // the instances' copy first
      destroyBuffer(gpu_.allocator, piece.instances);
      throw;
    }
    piece.staged_value = stagingPendingValue(gpu_.staging);
    return piece;
  }

  void destroyPiece(Piece& piece) {
    destroyBuffer(gpu_.allocator, piece.instances);
    destroyCullBatch(gpu_.allocator, gpu_.device.device, piece.cull);
  }

 public:

  void setColorShader(std::span<const uint32_t> fragment_spirv,
                      std::span<const uint32_t> grammar_for_bin) override {
    checkComposedShader(fragment_spirv, "facade colour shader");
    // No frame is in flight between render() calls, so the old pipelines can go now.
    destroyGrammarPipelines();
    grammar_spirv_.assign(fragment_spirv.begin(), fragment_spirv.end());
    grammar_for_bin_.assign(grammar_for_bin.begin(), grammar_for_bin.end());
    grammar_ = !fragment_spirv.empty();
  }

  // Shaders composed at run time (scene/facade_shader) against the layout built here: a
  // mismatch is a composition defect, better named now than as a device fault later.
  void checkComposedShader(std::span<const uint32_t> spirv, const char* what) const {
    if (spirv.empty()) return;
    const std::span<const VkDescriptorSetLayoutBinding> layouts[] = {gpu_.frame_set_bindings,
                                                                      detail_->colorBindings()};
    const std::string problem = interfaceMismatch(reflectSpirv(spirv, what), layouts);
    if (problem.empty()) return;
    std::fprintf(stderr, "polis: %s: %s\n", what, problem.c_str());
    ENGINE_FATAL("a composed facade shader does not fit the facade pipeline layout");
  }

  void setProxyShader(std::span<const uint32_t> fragment_spirv, float depth_m,
                      float lod_m) override {
    VkDevice device = gpu_.device.device;
    if (proxy_pipeline_) vkDestroyPipeline(device, proxy_pipeline_, nullptr);
    proxy_pipeline_ = VK_NULL_HANDLE;
    proxy_ = {depth_m, lod_m};
    if (fragment_spirv.empty() || depth_m <= 0 || lod_m <= 0) return;
    checkComposedShader(fragment_spirv, "facade proxy shader");
    GraphicsPipelineDesc desc;
    desc.vertex = createShaderModule(device, "facade_proxy.vert");
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = fragment_spirv.size_bytes();
    info.pCode = fragment_spirv.data();
    VK_CHECK(vkCreateShaderModule(device, &info, nullptr, &desc.fragment));
    const VkSpecializationMapEntry entries[] = {
        {0, offsetof(ProxyParameters, depth_m), sizeof(float)},
        {1, offsetof(ProxyParameters, lod_m), sizeof(float)}};
    const VkSpecializationInfo specialization{2, entries, sizeof(ProxyParameters), &proxy_};
    desc.vertex_specialization = &specialization;
    desc.layout = layout_;
    desc.vertex_input = facadeVertexInput();
    desc.color_format = gpu_.color_format;
    desc.depth_format = gpu_.depth_format;
    // Entry points nothing opaque hides: the prepass depth, tested, never written.
    desc.depth_compare = VK_COMPARE_OP_GREATER_OR_EQUAL;
    desc.depth_write = false;
    desc.color_write = false;
    proxy_pipeline_ = createGraphicsPipeline(device, desc);
    vkDestroyShaderModule(device, desc.vertex, nullptr);
    vkDestroyShaderModule(device, desc.fragment, nullptr);
  }

  uint64_t facadeCount() const override { return count_; }

  void depth(PassContext& pass) override { draw(pass, false); }
  void color(PassContext& pass) override {
    draw(pass, true);
    // Only over a finished prepass: without one, depth is still being written by the modules.
    if (pass.kind == PassKind::ColorAfterPrepass && proxies_this_frame_ && proxy_pipeline_ &&
        drawsDetail())
      drawProxies(pass);
  }

 private:
  GraphicsPipelineDesc wallPipelineDesc() const {
    GraphicsPipelineDesc desc;
    desc.layout = layout_;
    desc.vertex_input = facadeVertexInput();
    desc.color_format = gpu_.color_format;
    desc.depth_format = gpu_.depth_format;
    return desc;
  }

  // The depth variant and the flat walls: always there, so any frame may draw walls flat.
  void buildFlatPipelines() {
    VkDevice device = gpu_.device.device;
    GraphicsPipelineDesc desc = wallPipelineDesc();
    desc.vertex = createShaderModule(device, "facade.vert");
    desc.fragment = createShaderModule(device, "facade_flat.frag");
    pipelines_ = createPassPipelines(device, desc);
    vkDestroyShaderModule(device, desc.vertex, nullptr);
    vkDestroyShaderModule(device, desc.fragment, nullptr);
  }

  // The grammar shader specialized to `grammar` (kFacadeAnyGrammar: unspecialized), built the
  // first time a frame draws walls with it: a library has a few grammars, and a view or a test
  // often needs only some.
  const PassPipelines& grammarPipelines(uint32_t grammar) {
    auto it = grammar_pipelines_.find(grammar);
    if (it != grammar_pipelines_.end()) return it->second;
    VkDevice device = gpu_.device.device;
    GraphicsPipelineDesc desc = wallPipelineDesc();
    desc.vertex = createShaderModule(device, "facade.vert");
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = grammar_spirv_.size() * sizeof(uint32_t);
    info.pCode = grammar_spirv_.data();
    VK_CHECK(vkCreateShaderModule(device, &info, nullptr, &desc.fragment));
    const VkSpecializationMapEntry entry{kFacadeGrammarConstantId, 0, sizeof(uint32_t)};
    const VkSpecializationInfo specialization{1, &entry, sizeof(uint32_t), &grammar};
    desc.fragment_specialization = &specialization;
    const PassPipelines& built = grammar_pipelines_[grammar] = createPassPipelines(device, desc);
    vkDestroyShaderModule(device, desc.vertex, nullptr);
    vkDestroyShaderModule(device, desc.fragment, nullptr);
    return built;
  }

  void destroyGrammarPipelines() {
    for (auto& [grammar, pipelines] : grammar_pipelines_)
      destroyPassPipelines(gpu_.device.device, pipelines);
    grammar_pipelines_.clear();
  }

  // The grammar bin b's walls are drawn with.
  uint32_t grammarOfBin(uint32_t bin) const {
    if (bin >= grammar_for_bin_.size()) return kFacadeAnyGrammar;
    return grammar_for_bin_[bin];
  }

  void draw(PassContext& pass, bool color) {
    if (pieces_.empty()) return;
    if (color && grammar_ && grammar_this_frame_) {
      drawGrammarWalls(pass);
      return;
    }
    vkCmdBindPipeline(pass.command_buffer, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      pass.select(pipelines_));
    for (const Piece& piece : pieces_) {
      if (!pass.mayDraw(piece.box.lo, piece.box.hi)) continue;
      const VkDeviceSize offset = 0;
      if (culled_ && pass.viewCulled()) {
        vkCmdBindVertexBuffers(pass.command_buffer, gpu::kFacadeBinding, 1,
                               &piece.cull.output.buffer, &offset);
        vkCmdDrawIndirectCount(pass.command_buffer, piece.cull.state.buffer,
                               CullBatch::commandOffset(0), piece.cull.state.buffer,
                               CullBatch::kSingleDrawCountOffset, 1, 4 * sizeof(uint32_t));
        continue;
      }
      vkCmdBindVertexBuffers(pass.command_buffer, gpu::kFacadeBinding, 1, &piece.instances.buffer,
                             &offset);
      vkCmdDraw(pass.command_buffer, kVerticesPerWall, piece.count, 0, 0);
    }
  }

  // Pipeline by pipeline, each piece's bins of that grammar.
  void drawGrammarWalls(PassContext& pass) {
    std::vector<uint32_t> grammars;
    for (uint32_t b = 0; b < kMaxBins; ++b) {
      const bool used = std::any_of(pieces_.begin(), pieces_.end(), [&](const Piece& p) {
        return b < p.bin_count && p.bin_first[b + 1] > p.bin_first[b];
      });
      if (used && std::find(grammars.begin(), grammars.end(), grammarOfBin(b)) == grammars.end())
        grammars.push_back(grammarOfBin(b));
    }
    const bool culled = culled_ && pass.viewCulled();
    for (uint32_t grammar : grammars) {
      vkCmdBindPipeline(pass.command_buffer, VK_PIPELINE_BIND_POINT_GRAPHICS,
                        pass.select(grammarPipelines(grammar)));
      detail_->bindForColor(pass.command_buffer, layout_);
      for (const Piece& piece : pieces_) {
        const VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(pass.command_buffer, gpu::kFacadeBinding, 1,
                               culled ? &piece.cull.output.buffer : &piece.instances.buffer, &offset);
        for (uint32_t b = 0; b < piece.bin_count; ++b) {
          const uint32_t first = piece.bin_first[b], count = piece.bin_first[b + 1] - first;
          if (count == 0 || grammarOfBin(b) != grammar) continue;
          // A batch of one bin has its single command where unbinned batches keep it.
          const VkDeviceSize command = piece.bin_count == 1 ? CullBatch::commandOffset(0)
                                                            : CullBatch::binCommandOffset(b);
          if (culled)
            vkCmdDrawIndirectCount(pass.command_buffer, piece.cull.state.buffer,
                                   command, piece.cull.state.buffer,
                                   CullBatch::kSingleDrawCountOffset, 1, 4 * sizeof(uint32_t));
          else
            vkCmdDraw(pass.command_buffer, kVerticesPerWall, count, 0, first);
        }
      }
    }
  }

  // Every wall in reach, not the culled list: a proxy stands for detail whose wall may be off
  // screen. Walls whose slab is beyond reach, outside the frustum or wholly inside the image
  // need none (inside it, the walls' own pixels ask for their cells); the others' instances are
  // copied into one buffer, so the proxies are one draw whose vertices all do work.
  void gatherProxies(VkCommandBuffer command_buffer) {
    const float reach = proxy_.lod_m + proxy_.depth_m;
    const glm::vec3 slab(proxy_.depth_m);  // the slabs reach this far out of the walls
    auto wanted = [&](const WallBox& box) {
      const glm::vec3 lo = box.lo - slab, hi = box.hi + slab;
      return glm::distance(glm::clamp(eye_, lo, hi), eye_) <= reach &&
             mayBeVisible(frustum_, lo, hi) && !whollyInside(frustum_, lo, hi);
    };
    std::vector<std::vector<VkBufferCopy>> copies(pieces_.size());
    const VkDeviceSize stride = sizeof(gpu::FacadeInstance);
    for (size_t p = 0; p < pieces_.size(); ++p) {
      const Piece& piece = pieces_[p];
      for (const WallRun& run : piece.runs) {
        if (!wanted(run.box)) continue;
        for (uint32_t i = run.first; i < run.first + run.count; ++i) {
          if (!wanted(piece.walls[i])) continue;
          std::vector<VkBufferCopy>& regions = copies[p];
          if (!regions.empty() && regions.back().srcOffset + regions.back().size == i * stride) {
            regions.back().size += stride;  // consecutive walls: one region
          } else {
            regions.push_back({i * stride, proxy_count_ * stride, stride});
          }
          ++proxy_count_;
        }
      }
    }
    if (proxy_count_ == 0) return;
    if (proxy_walls_.size < proxy_count_ * stride) {
      // No frame is in flight while this one records, so the smaller buffer can go now.
      destroyBuffer(gpu_.allocator, proxy_walls_);
      proxy_walls_ = createBuffer(gpu_.allocator, std::max<VkDeviceSize>(proxy_count_, 1024) * 2 * stride,
                                  VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                  MemoryUsage::DeviceLocal);
    }
    // The last frame's proxies read the buffer this copy overwrites, this frame's colour pass
    // what it writes: "facade.proxies" (declareUses).
    for (size_t p = 0; p < pieces_.size(); ++p) {
      if (copies[p].empty()) continue;
      vkCmdCopyBuffer(command_buffer, pieces_[p].instances.buffer, proxy_walls_.buffer,
                      static_cast<uint32_t>(copies[p].size()), copies[p].data());
    }
  }

  void drawProxies(PassContext& pass) {
    if (proxy_count_ == 0) return;
    vkCmdBindPipeline(pass.command_buffer, VK_PIPELINE_BIND_POINT_GRAPHICS, proxy_pipeline_);
    detail_->bindForColor(pass.command_buffer, layout_);
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(pass.command_buffer, gpu::kFacadeBinding, 1, &proxy_walls_.buffer,
                           &offset);
    vkCmdDraw(pass.command_buffer, kVerticesPerProxy, proxy_count_, 0, 0);
  }

  GpuContext& gpu_;
  std::unique_ptr<FacadeDetail> detail_;
  VkPipeline proxy_pipeline_ = VK_NULL_HANDLE;
  ProxyParameters proxy_{0, 0};
  bool proxies_this_frame_ = true;
  glm::vec3 eye_{0};  // this frame's camera, for the proxies' reach
  Frustum frustum_{};
  Buffer proxy_walls_;        // this frame's walls that need a proxy, copied from their pieces
  uint32_t proxy_count_ = 0;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  CullPipeline cull_pipeline_;
  bool culled_ = false;  // this frame draws the cull pass's output
  bool grammar_ = false;  // the colour shader is a grammar's (it writes detail requests)
  bool grammar_this_frame_ = true;
  std::vector<uint32_t> grammar_spirv_;
  std::vector<uint32_t> grammar_for_bin_;
  std::map<uint32_t, PassPipelines> grammar_pipelines_;  // by specialized grammar
  PassPipelines pipelines_;  // the depth variant and flat walls
  std::vector<Piece> pieces_;
  RetiredPieces<Piece> retired_;  // replaced or removed, waiting for their copies
  uint64_t count_ = 0;
};

}  // namespace

std::unique_ptr<FacadeWalls> createFacadeWalls(GpuContext& gpu) {
  return std::make_unique<FacadeWallsImpl>(gpu);
}

}  // namespace polis
