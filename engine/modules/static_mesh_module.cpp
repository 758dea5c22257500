#include "engine/modules/static_mesh_module.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <vector>

#include "engine/device.hpp"
#include "engine/gpu_cull.hpp"
#include "engine/modules/mesh_buffers.hpp"
#include "engine/range_lod.hpp"
#include "engine/retired_pieces.hpp"
#include "engine/staging.hpp"

namespace polis {
namespace {

// Bounds grow by this much before the test: the GPU tests in float, and a building dropped by
// mistake would leave a hole.
constexpr float kBoundsMarginM = 0.25f;

struct Piece {
  std::optional<uint64_t> key;  // appended pieces have none
  MeshBuffers mesh;
  CullBatch cull;             // empty without a cull label
  uint64_t staged_value = 0;  // staging timeline value that completes its copies
  glm::vec3 lo{0}, hi{0};     // its vertices' bounds, for the shadow cascades' piece test
};

constexpr float kLevelPieceM = 0.01f;

void boundVertices(Piece& piece, std::span<const MeshVertex> vertices) {
  piece.lo = glm::vec3(std::numeric_limits<float>::max());
  piece.hi = glm::vec3(-std::numeric_limits<float>::max());
  for (const MeshVertex& v : vertices) {
    piece.lo = glm::min(piece.lo, v.position);
    piece.hi = glm::max(piece.hi, v.position);
  }
}

class StaticMeshModuleImpl final : public StaticMeshModule {
 public:
  StaticMeshModuleImpl(GpuContext& gpu, const char* name, const char* fragment_shader,
                       const char* cull_label, uint32_t lod_levels)
      : gpu_(gpu), name_(name), cull_label_(cull_label),
        lod_levels_(std::clamp<uint32_t>(lod_levels, 1, gpu::kCullMaxLods)),
        pipelines_(createCityVertexPipelines(gpu, fragment_shader)) {
    if (cull_label_) cull_pipeline_ = createCullPipeline(gpu.device.device);
  }

  ~StaticMeshModuleImpl() override {
    // The frame pipeline waits for every staged copy before destroying modules.
    for (Piece& piece : pieces_) destroyPiece(piece);
    retired_.destroyAll([&](Piece& piece) { destroyPiece(piece); });
    destroyPassPipelines(gpu_.device.device, pipelines_);
    destroyCullPipeline(gpu_.device.device, cull_pipeline_);
  }

  void append(std::span<const MeshVertex> vertices, std::span<const uint32_t> indices,
              std::span<const MeshRange> ranges) override {
    if (indices.empty()) return;
    pieces_.push_back(upload(std::nullopt, vertices, indices, ranges));
  }

  void setPiece(uint64_t key, std::span<const MeshVertex> vertices,
                std::span<const uint32_t> indices, std::span<const MeshRange> ranges) override {
    collectRetired();
    auto it = find(key);
    if (indices.empty() || vertices.empty()) {
      if (it != pieces_.end()) retire(it);
      return;
    }
    Piece piece = upload(key, vertices, indices, ranges);
    if (it == pieces_.end()) {
      pieces_.push_back(std::move(piece));
      return;
    }
    retired_.add(std::move(*it));
    *it = std::move(piece);
  }

  void removePiece(uint64_t key) override {
    collectRetired();
    auto it = find(key);
    if (it != pieces_.end()) retire(it);
  }

  std::size_t pieceCount() const override { return pieces_.size(); }
  std::size_t retiredCount() const override { return retired_.size(); }

  const char* name() const override { return name_; }
  // Outside any pass: a frame has waited for every earlier upload, so most retired buffers
  // can go now. The cull pass runs once, so the prepass and the colour pass draw the same.
  void prepare(FrameContext& frame) override {
    collectRetired();
    culled_ = cull_label_ && frame.options.cull;
  }

  void cull(FrameContext& frame) override {
    if (!culled_) return;
    std::vector<const CullBatch*> batches;
    for (const Piece& piece : pieces_) batches.push_back(&piece.cull);
    CullView view = cullView(frame.uniforms.view_proj, frame.camera.position);
    view.lod = frame.options.lod;
    view.lod_distances_m = {frame.options.building_lod_distances_m[0],
                            frame.options.building_lod_distances_m[1]};
    recordCull(frame.command_buffer, cull_pipeline_, batches, view);
  }
  uint32_t passes() const override { return kOpaquePasses | (cull_label_ ? kPassCull : 0u); }
  void depth(PassContext& pass) override { draw(pass); }
  void color(PassContext& pass) override { draw(pass); }

  void reportCulling(std::vector<CullCount>& counts) const override {
    if (!cull_label_) return;
    CullCount count{cull_label_};
    for (const Piece& piece : pieces_) {
      count.total += piece.cull.object_count;
      // x: every range drawn, y and z: of them at levels 1 and 2.
      const glm::uvec4 drawn = culled_ ? readCullCounts(piece.cull)
                                       : glm::uvec4(piece.cull.object_count, 0, 0, 0);
      count.drawn += drawn.x;
      count.drawn_per_level[0] += drawn.x - drawn.y - drawn.z;
      count.drawn_per_level[1] += drawn.y;
      count.drawn_per_level[2] += drawn.z;
      count.indices_drawn += culled_ ? readCullDrawnIndices(piece.cull) : piece.mesh.index_count;
    }
    counts.push_back(count);
  }

 private:
  Piece upload(std::optional<uint64_t> key, std::span<const MeshVertex> vertices,
               std::span<const uint32_t> indices, std::span<const MeshRange> ranges) {
    if (!cull_label_) {
      Piece piece{key, uploadMesh(gpu_, vertices, indices), {}, 0};
      piece.staged_value = stagingPendingValue(gpu_.staging);
      boundVertices(piece, vertices);
      return piece;
    }
    const std::vector<MeshRange> covered =
        coverIndexRanges(ranges, static_cast<uint32_t>(indices.size()));
    // Distance levels only add indices after the piece's own (levels share its vertices);
    // unculled frames draw indices [0, indices.size()) as before.
    std::vector<MeshLodLevel> objects(covered.size());
    for (std::size_t i = 0; i < covered.size(); ++i)
      objects[i] = {covered[i].first_index, covered[i].index_count};
    const RangeLods lods = buildRangeLods(vertices, indices, objects, lod_levels_);
    Piece piece{key, uploadMesh(gpu_, vertices, lods.indices), {}, 0};
    piece.mesh.index_count = static_cast<uint32_t>(indices.size());
    try {
      piece.cull = createRangeCullBatch(gpu_, cull_pipeline_, vertices, lods.indices, covered,
                                        kBoundsMarginM, {lods.ranges, lods.levels});
    } catch (const GpuMemoryExhausted&) {
      waitStaging(gpu_.staging, flushStaging(gpu_.staging));  // the mesh's copies first
      destroyMeshBuffers(gpu_.allocator, piece.mesh);
      throw;
    }
    piece.staged_value = stagingPendingValue(gpu_.staging);
    boundVertices(piece, vertices);
    return piece;
  }

  void destroyPiece(Piece& piece) {
    destroyMeshBuffers(gpu_.allocator, piece.mesh);
    destroyCullBatch(gpu_.allocator, gpu_.device.device, piece.cull);
  }

  std::vector<Piece>::iterator find(uint64_t key) {
    return std::find_if(pieces_.begin(), pieces_.end(),
                        [&](const Piece& p) { return p.key == key; });
  }

  void retire(std::vector<Piece>::iterator it) {
    retired_.add(std::move(*it));
    pieces_.erase(it);
  }

  void collectRetired() {
    retired_.collect(gpu_.staging, [&](Piece& piece) { destroyPiece(piece); });
  }

  void draw(PassContext& pass) {
    if (pieces_.empty()) return;
    vkCmdBindPipeline(pass.command_buffer, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      pass.select(pipelines_));
    for (const Piece& piece : pieces_) {
      if (!pass.mayDraw(piece.lo, piece.hi)) continue;
      // A level piece (the flat ground) could only shadow what lies under it.
      if (pass.kind == PassKind::Shadow && piece.hi.z - piece.lo.z < kLevelPieceM) continue;
      if (!culled_ || !pass.viewCulled()) {
        drawMesh(pass.command_buffer, piece.mesh);
        continue;
      }
      bindMesh(pass.command_buffer, piece.mesh);
      drawCulledRanges(pass.command_buffer, piece.cull);
    }
  }

  GpuContext& gpu_;
  const char* name_;
  const char* cull_label_;
  uint32_t lod_levels_;  // per culled range, level 0 included
  bool culled_ = false;  // this frame draws the cull pass's output
  PassPipelines pipelines_;
  CullPipeline cull_pipeline_;
  std::vector<Piece> pieces_;
  RetiredPieces<Piece> retired_;  // replaced or removed, waiting for their copies
};

}  // namespace

std::unique_ptr<StaticMeshModule> createStaticMeshModule(GpuContext& gpu, const char* name,
                                                         const char* fragment_shader,
                                                         const char* cull_label,
                                                         std::span<const MeshVertex> vertices,
                                                         std::span<const uint32_t> indices,
                                                         uint32_t lod_levels) {
  auto module =
      std::make_unique<StaticMeshModuleImpl>(gpu, name, fragment_shader, cull_label, lod_levels);
  module->append(vertices, indices, {});
  return module;
}

}  // namespace polis
