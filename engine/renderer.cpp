// Renderer: the public face (renderer.hpp) over the Vulkan context and the frame pipeline.
#include "engine/renderer.hpp"

#include <limits>
#include <span>
#include <vector>

#include <glm/common.hpp>

#include "city/ground_layers.hpp"
#include "city/terrain.hpp"
#include "engine/frame_pipeline.hpp"
#include "engine/staging.hpp"
#include "engine/modules/ground_layers_module.hpp"
#include "engine/modules/ground_module.hpp"
#include "engine/modules/lamp_glow_module.hpp"
#include "engine/modules/sky_module.hpp"
#include "engine/modules/facade_module.hpp"
#include "engine/modules/instanced_module.hpp"
#include "engine/modules/static_mesh_module.hpp"
#include "engine/modules/terrain_module.hpp"
#include "engine/vulkan_context.hpp"

namespace polis {
namespace {

class VulkanRenderer final : public Renderer {
 public:
  explicit VulkanRenderer(const DeviceOptions& options)
      : context_(createVulkanContext(options)),
        frame_(std::make_unique<FramePipeline>(context_->device, context_->allocator,
                                               context_->staging)) {
    // Both draw nothing unless a frame brings FrameOptions::atmosphere.
    frame_->addModule(createSkyModule(frame_->gpuContext()));
    frame_->addModule(createPrecipitationModule(frame_->gpuContext()));
    frame_->addModule(createLampGlowModule(frame_->gpuContext(), frame_->lights()));
  }

  ~VulkanRenderer() override {
    // Modules and targets first: their memory goes back to the allocator the context destroys.
    frame_.reset();
    context_.reset();
  }

  std::string deviceName() const override { return context_->device.properties.deviceName; }

  void setLights(const LightSet& lights, std::span<const LightSource> extra) override {
    frame_->lights().setLights(lights);
    frame_->lights().setExtraLights(extra);
  }

  void finishUploads() override { waitStaging(context_->staging, flushStaging(context_->staging)); }

  // Modules by name, each in its place: buildings before the ground (without a prepass they
  // occlude much of it), then the terrain or the flat quad, then the layers on top of it.
  void setCity(const CityMesh& mesh) override {
    beginCity();
    appendCity(mesh, {0, mesh.vertices.size(), 0, mesh.indices.size(), 0, mesh.facades.size()});
  }

  void beginCity() override {
    // Roofs and floors simplified for distance (levels 1 and 2); walls are facades.
    auto module = createStaticMeshModule(frame_->gpuContext(), "buildings", "mesh.frag",
                                         "buildings", {}, {}, 3);
    buildings_ = module.get();
    frame_->replaceModule("buildings", std::move(module));
    auto facades = createFacadeModule(frame_->gpuContext());
    facades_ = facades.get();
    if (!facade_spirv_.empty()) facades_->setColorShader(facade_spirv_, grammar_for_class_);
    facades_->setProxyShader(proxy_spirv_, proxy_depth_m_, proxy_lod_m_);
    applyFacadeAssets();
    frame_->replaceModule("facades", std::move(facades));
    city_min_ = glm::vec3(std::numeric_limits<float>::max());
    city_max_ = glm::vec3(-std::numeric_limits<float>::max());
    ground_stale_ = true;
  }

  uint64_t setCityPiece(uint64_t key, const CityMesh& mesh) override {
    if (!buildings_) beginCity();
    const MemoryKindScope kind(context_->allocator, MemoryKind::Buildings);
    const VkDeviceSize before = context_->allocator.allocated_bytes[static_cast<int>(MemoryKind::Buildings)];
    buildings_->setPiece(key, mesh.vertices, mesh.indices,
                         buildingRanges(mesh, {0, mesh.vertices.size(), 0, mesh.indices.size(), 0, 0}));
    facades_->setPiece(key, mesh.facades);
    growCityBounds(mesh, {0, mesh.vertices.size(), 0, mesh.indices.size(), 0, mesh.facades.size()});
    return context_->allocator.allocated_bytes[static_cast<int>(MemoryKind::Buildings)] - before;
  }

  void removeCityPiece(uint64_t key) override {
    if (!buildings_) return;
    buildings_->removePiece(key);
    facades_->removePiece(key);
  }

  GpuMemoryReport gpuMemory() const override {
    const MemoryAllocator& allocator = context_->allocator;
    GpuMemoryReport report;
    for (int k = 0; k < kMemoryKindCount; ++k)
      report.kinds.push_back({kMemoryKindNames[k], allocator.live_bytes[k], allocator.peak_bytes[k]});
    report.peak_total_bytes = allocator.peak_total_bytes;
    report.block_bytes = memoryStats(allocator).block_bytes;
    return report;
  }

  void appendCity(const CityMesh& mesh, const CityMeshRange& range) override {
    if (!buildings_) beginCity();
    const MemoryKindScope kind(context_->allocator, MemoryKind::Buildings);
    const std::span<const CityVertex> vertices(mesh.vertices.data() + range.first_vertex,
                                               range.vertex_count);
    // Each piece is its own vertex buffer, so its indices are rebased onto it.
    std::vector<uint32_t> indices(range.index_count);
    const auto base = static_cast<uint32_t>(range.first_vertex);
    for (std::size_t i = 0; i < range.index_count; ++i)
      indices[i] = mesh.indices[range.first_index + i] - base;
    buildings_->append(vertices, indices, buildingRanges(mesh, range));
    facades_->append(std::span<const FacadeFrame>(mesh.facades.data() + range.first_facade,
                                                  range.facade_count));
    growCityBounds(mesh, range);
  }

  void setFacadeAssets(std::span<const FacadeAssetMesh* const> assets) override {
    facade_assets_.clear();
    for (const FacadeAssetMesh* a : assets) facade_assets_.push_back(a ? *a : FacadeAssetMesh{});
    applyFacadeAssets();
  }

  void applyFacadeAssets() {
    if (!facades_) return;
    std::vector<const FacadeAssetMesh*> meshes;
    for (const FacadeAssetMesh& m : facade_assets_) meshes.push_back(m.indices.empty() ? nullptr : &m);
    facades_->setDetailAssets(meshes);
  }

  std::vector<uint8_t> bakedFacadeAsset(uint32_t id) override {
    return facades_ ? facades_->bakedDetailAsset(id) : std::vector<uint8_t>{};
  }

  void setFacadeProxyShader(std::span<const uint32_t> fragment_spirv, float depth_m,
                            float lod_m) override {
    proxy_spirv_.assign(fragment_spirv.begin(), fragment_spirv.end());
    proxy_depth_m_ = depth_m;
    proxy_lod_m_ = lod_m;
    if (facades_) facades_->setProxyShader(proxy_spirv_, depth_m, lod_m);
  }

  void setFacadeShader(std::span<const uint32_t> fragment_spirv,
                       std::span<const uint32_t> grammar_for_class) override {
    facade_spirv_.assign(fragment_spirv.begin(), fragment_spirv.end());
    grammar_for_class_.assign(grammar_for_class.begin(), grammar_for_class.end());
    if (facades_) facades_->setColorShader(facade_spirv_, grammar_for_class_);
  }

  void setGround(const GroundScene& ground) override {
    GpuContext& gpu = frame_->gpuContext();
    has_terrain_ = ground.terrain && !ground.terrain->empty();
    has_layers_ = ground.layers && !ground.layers->indices.empty();
    if (has_layers_) {
      layers_min_ = ground.layers->bounds_min;
      layers_max_ = ground.layers->bounds_max;
    }
    if (has_terrain_) {
      frame_->replaceModule("ground", nullptr);
      const MemoryKindScope kind(context_->allocator, MemoryKind::Terrain);
      frame_->replaceModule("terrain", createTerrainModule(gpu, *ground.terrain));
    } else {
      frame_->replaceModule("terrain", nullptr);
      replaceFlatGround();
    }
    const MemoryKindScope kind(context_->allocator, MemoryKind::GroundLayers);
    frame_->replaceModule("ground layers",
                          has_layers_ ? createGroundLayersModule(gpu, *ground.layers) : nullptr);
  }

  void setInstances(std::span<const InstancedMesh> meshes) override {
    const MemoryKindScope kind(context_->allocator, MemoryKind::Instances);
    frame_->replaceModule("trees", meshes.empty() ? nullptr
                                                  : createInstancedModule(frame_->gpuContext(),
                                                                          "trees", meshes));
  }

  FrameResult render(const Camera& camera, const FrameOptions& options) override {
    // The flat quad is sized once the city stopped growing, not once per streamed piece.
    if (ground_stale_ && !has_terrain_) replaceFlatGround();
    ground_stale_ = false;
    FrameResult result = frame_->render(camera, options);
    if (facades_) result.facade_detail_instances = facades_->lastDetailInstances();
    return result;
  }

  uint32_t validationMessageCount() const override { return context_->validation_messages.load(); }
  VulkanContext& vulkanContext() override { return *context_; }
  const RenderTargets& renderTargets() const override { return frame_->targets(); }

 private:
  // Each building's indices, relative to `range` (a piece): the objects the GPU culls.
  static std::vector<MeshRange> buildingRanges(const CityMesh& mesh, const CityMeshRange& range) {
    std::vector<MeshRange> ranges;
    const std::size_t end = range.first_index + range.index_count;
    for (const BuildingDraw& b : mesh.buildings) {
      if (b.index_count == 0 || b.first_index < range.first_index || b.first_index >= end) continue;
      ranges.push_back({static_cast<uint32_t>(b.first_index - range.first_index), b.index_count});
    }
    return ranges;
  }

  // The flat quad grows with the city; a replaced tile never shrinks it (its buildings are the
  // same footprints at other heights), so the quad depends only on what was ever uploaded.
  void growCityBounds(const CityMesh& mesh, const CityMeshRange& range) {
    for (std::size_t v = range.first_vertex; v < range.first_vertex + range.vertex_count; ++v) {
      city_min_ = glm::min(city_min_, mesh.vertices[v].position);
      city_max_ = glm::max(city_max_, mesh.vertices[v].position);
    }
    for (std::size_t f = range.first_facade; f < range.first_facade + range.facade_count; ++f) {
      const FacadeFrame& frame = mesh.facades[f];
      city_min_ = glm::min(city_min_, glm::min(frame.start_base, frame.end_top));
      city_max_ = glm::max(city_max_, glm::max(frame.start_base, frame.end_top));
    }
    ground_stale_ = true;
  }

  // The flat quad covers the city and its ground layers (which reach beyond the buildings).
  void replaceFlatGround() {
    const bool has_city = city_min_.x <= city_max_.x;  // an empty city has inverted bounds
    const glm::vec3 city_lo = has_city ? city_min_ : glm::vec3(0), city_hi = has_city ? city_max_ : glm::vec3(0);
    const glm::vec3 lo = has_layers_ ? glm::min(city_lo, layers_min_) : city_lo;
    const glm::vec3 hi = has_layers_ ? glm::max(city_hi, layers_max_) : city_hi;
    const MemoryKindScope kind(context_->allocator, MemoryKind::Terrain);
    frame_->replaceModule("ground", createGroundModule(frame_->gpuContext(), lo, hi));
  }

  std::unique_ptr<VulkanContext> context_;
  std::unique_ptr<FramePipeline> frame_;
  StaticMeshModule* buildings_ = nullptr;  // owned by frame_
  FacadeModule* facades_ = nullptr;        // owned by frame_
  std::vector<uint32_t> facade_spirv_;     // empty: flat walls
  std::vector<uint32_t> grammar_for_class_;
  std::vector<uint32_t> proxy_spirv_;      // empty: no detail proxy volumes
  float proxy_depth_m_ = 0, proxy_lod_m_ = 0;
  std::vector<FacadeAssetMesh> facade_assets_;  // by asset id - 1; empty mesh: absent
  bool ground_stale_ = false;
  bool has_terrain_ = false;
  bool has_layers_ = false;
  glm::vec3 city_min_{0}, city_max_{0};
  glm::vec3 layers_min_{0}, layers_max_{0};
};

}  // namespace

std::unique_ptr<Renderer> Renderer::create(const DeviceOptions& options) {
  return std::make_unique<VulkanRenderer>(options);
}

}  // namespace polis
