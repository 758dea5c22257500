// Renderer: the public face (renderer.hpp) over the Vulkan context and the frame pipeline.
#include "engine/renderer.hpp"

#include <limits>
#include <optional>
#include <span>
#include <vector>

#include <glm/common.hpp>

#include "engine/frame_pipeline.hpp"
#include "engine/staging.hpp"
#include "engine/modules/ground_layers_module.hpp"
#include "engine/modules/ground_module.hpp"
#include "engine/modules/lamp_glow_module.hpp"
#include "engine/modules/precipitation_module.hpp"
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

  void setLights(std::span<const Light> lights, LightSwitch on,
                 std::span<const Light> extra) override {
    frame_->lights().setLights(lights, std::move(on));
    frame_->lights().setExtraLights(extra);
  }

  void finishUploads() override { waitStaging(context_->staging, flushStaging(context_->staging)); }

  // Modules by name, each in its place: buildings before the ground (without a prepass they
  // occlude much of it), then the terrain or the flat quad, then the layers on top of it.
  void setBuildings(const BuildingsInput& buildings) override {
    beginBuildings();
    appendBuildings(buildings);
  }

  void beginBuildings() override {
    // Roofs and floors simplified for distance (levels 1 and 2); walls are facades.
    auto module = createStaticMeshModule(frame_->gpuContext(), "buildings", "mesh.frag",
                                         "buildings", {}, {}, 3);
    buildings_ = module.get();
    frame_->replaceModule("buildings", std::move(module));
    auto facades = createFacadeModule(frame_->gpuContext());
    facades_ = facades.get();
    if (!facade_spirv_.empty()) facades_->setColorShader(facade_spirv_, grammar_for_bin_);
    facades_->setProxyShader(proxy_spirv_, proxy_depth_m_, proxy_lod_m_);
    if (sign_atlas_) facades_->setSignAtlas(*sign_atlas_);
    applyFacadeAssets();
    frame_->replaceModule("facades", std::move(facades));
    city_min_ = glm::vec3(std::numeric_limits<float>::max());
    city_max_ = glm::vec3(-std::numeric_limits<float>::max());
    ground_stale_ = true;
  }

  uint64_t setBuildingsPiece(uint64_t key, const BuildingsInput& buildings) override {
    if (!buildings_) beginBuildings();
    const MemoryKindScope kind(context_->allocator, MemoryKind::Buildings);
    const VkDeviceSize before = context_->allocator.allocated_bytes[static_cast<int>(MemoryKind::Buildings)];
    buildings_->setPiece(key, buildings.mesh.vertices, buildings.mesh.indices, buildings.mesh.objects);
    facades_->setPiece(key, buildings.walls);
    growBounds(buildings);
    return context_->allocator.allocated_bytes[static_cast<int>(MemoryKind::Buildings)] - before;
  }

  void removeBuildingsPiece(uint64_t key) override {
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

  void appendBuildings(const BuildingsInput& buildings) override {
    if (!buildings_) beginBuildings();
    const MemoryKindScope kind(context_->allocator, MemoryKind::Buildings);
    buildings_->append(buildings.mesh.vertices, buildings.mesh.indices, buildings.mesh.objects);
    facades_->append(buildings.walls);
    growBounds(buildings);
  }

  void setFacadeAssets(std::span<const DetailMesh* const> assets) override {
    facade_assets_.clear();
    for (const DetailMesh* a : assets) facade_assets_.push_back(a ? *a : DetailMesh{});
    applyFacadeAssets();
  }

  void setFacadeSignAtlas(const ImageRgba8& atlas) override {
    sign_atlas_ = atlas;
    if (facades_) facades_->setSignAtlas(atlas);
  }

  void applyFacadeAssets() {
    if (!facades_) return;
    std::vector<const DetailMesh*> meshes;
    for (const DetailMesh& m : facade_assets_) meshes.push_back(m.indices.empty() ? nullptr : &m);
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
                       std::span<const uint32_t> grammar_for_bin) override {
    facade_spirv_.assign(fragment_spirv.begin(), fragment_spirv.end());
    grammar_for_bin_.assign(grammar_for_bin.begin(), grammar_for_bin.end());
    if (facades_) facades_->setColorShader(facade_spirv_, grammar_for_bin_);
  }

  void setGround(const GroundInput& ground) override {
    GpuContext& gpu = frame_->gpuContext();
    has_terrain_ = ground.terrain != nullptr;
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
    return frame_->render(camera, options);
  }

  RenderModule* findModule(std::string_view name) override { return frame_->findModule(name); }

  RenderModule& addModule(const ModuleRegistration& registration,
                          std::unique_ptr<RenderModule> module) override {
    RenderModule& placed = *module;
    frame_->setModule(registration, std::move(module));
    return placed;
  }

  void removeModule(std::string_view name) override {
    frame_->setModule(engineModule(name), nullptr);
  }

  GpuContext& gpuContext() override { return frame_->gpuContext(); }

  uint32_t validationMessageCount() const override { return context_->validation_messages.load(); }
  VulkanContext& vulkanContext() override { return *context_; }
  const RenderTargets& renderTargets() const override { return frame_->targets(); }

 private:
  // The flat quad grows with the buildings; a replaced tile never shrinks it (its buildings
  // are the same footprints at other heights), so the quad depends only on what was ever
  // uploaded.
  void growBounds(const BuildingsInput& buildings) {
    for (const MeshVertex& v : buildings.mesh.vertices) {
      city_min_ = glm::min(city_min_, v.position);
      city_max_ = glm::max(city_max_, v.position);
    }
    for (const gpu::FacadeInstance& wall : buildings.walls.walls) {
      city_min_ = glm::min(city_min_, glm::min(wallStartBase(wall), wallEndTop(wall)));
      city_max_ = glm::max(city_max_, glm::max(wallStartBase(wall), wallEndTop(wall)));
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
  std::vector<uint32_t> grammar_for_bin_;
  std::optional<ImageRgba8> sign_atlas_;
  std::vector<uint32_t> proxy_spirv_;      // empty: no detail proxy volumes
  float proxy_depth_m_ = 0, proxy_lod_m_ = 0;
  std::vector<DetailMesh> facade_assets_;  // by asset id - 1; empty mesh: absent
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
