#include "engine/modules/static_mesh_module.hpp"

#include <algorithm>
#include <optional>
#include <vector>

#include "engine/device.hpp"
#include "engine/modules/mesh_buffers.hpp"
#include "engine/staging.hpp"

namespace polis {
namespace {

struct Piece {
  std::optional<uint64_t> key;  // appended pieces have none
  MeshBuffers mesh;
  uint64_t staged_value = 0;  // staging timeline value that completes its copies
};

class StaticMeshModuleImpl final : public StaticMeshModule {
 public:
  StaticMeshModuleImpl(GpuContext& gpu, const char* name, const char* fragment_shader)
      : gpu_(gpu), name_(name), pipelines_(createCityVertexPipelines(gpu, fragment_shader)) {}

  ~StaticMeshModuleImpl() override {
    // The frame pipeline waits for every staged copy before destroying modules.
    for (Piece& piece : pieces_) destroyMeshBuffers(gpu_.allocator, piece.mesh);
    for (Piece& piece : retired_) destroyMeshBuffers(gpu_.allocator, piece.mesh);
    destroyPassPipelines(gpu_.device.device, pipelines_);
  }

  void append(std::span<const CityVertex> vertices, std::span<const uint32_t> indices) override {
    if (indices.empty()) return;
    pieces_.push_back(upload(std::nullopt, vertices, indices));
  }

  void setPiece(uint64_t key, std::span<const CityVertex> vertices,
                std::span<const uint32_t> indices) override {
    collectRetired();
    auto it = find(key);
    if (indices.empty() || vertices.empty()) {
      if (it != pieces_.end()) retire(it);
      return;
    }
    Piece piece = upload(key, vertices, indices);
    if (it == pieces_.end()) {
      pieces_.push_back(std::move(piece));
      return;
    }
    retired_.push_back(std::move(*it));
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
  // can go now.
  void prepare(FrameContext&) override { collectRetired(); }
  void depth(PassContext& pass) override { draw(pass); }
  void color(PassContext& pass) override { draw(pass); }

 private:
  Piece upload(std::optional<uint64_t> key, std::span<const CityVertex> vertices,
               std::span<const uint32_t> indices) {
    Piece piece{key, uploadMesh(gpu_, vertices, indices), 0};
    piece.staged_value = stagingPendingValue(gpu_.staging);
    return piece;
  }

  std::vector<Piece>::iterator find(uint64_t key) {
    return std::find_if(pieces_.begin(), pieces_.end(),
                        [&](const Piece& p) { return p.key == key; });
  }

  void retire(std::vector<Piece>::iterator it) {
    retired_.push_back(std::move(*it));
    pieces_.erase(it);
  }

  // Destroys retired buffers whose copies the GPU has finished: a buffer still named by a
  // recorded or running copy must not be destroyed (validation: "in use by a command buffer").
  // No frame is in flight between render() calls, so only the staging copies matter.
  void collectRetired() {
    if (retired_.empty()) return;
    const uint64_t completed = stagingCompleted(gpu_.staging);
    std::erase_if(retired_, [&](Piece& piece) {
      if (piece.staged_value > completed) return false;
      destroyMeshBuffers(gpu_.allocator, piece.mesh);
      return true;
    });
  }

  void draw(PassContext& pass) {
    if (pieces_.empty()) return;
    vkCmdBindPipeline(pass.command_buffer, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      pass.select(pipelines_));
    for (const Piece& piece : pieces_) drawMesh(pass.command_buffer, piece.mesh);
  }

  GpuContext& gpu_;
  const char* name_;
  PassPipelines pipelines_;
  std::vector<Piece> pieces_;
  std::vector<Piece> retired_;
};

}  // namespace

std::unique_ptr<StaticMeshModule> createStaticMeshModule(GpuContext& gpu, const char* name,
                                                         const char* fragment_shader,
                                                         std::span<const CityVertex> vertices,
                                                         std::span<const uint32_t> indices) {
  auto module = std::make_unique<StaticMeshModuleImpl>(gpu, name, fragment_shader);
  module->append(vertices, indices);
  return module;
}

}  // namespace polis
