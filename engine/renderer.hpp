#pragma once
// Public face of the engine for apps: create a headless device, register render modules,
// render frames offscreen and read them back. Nothing here needs a surface.
#include <cstdint>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/input/lights.hpp"
#include "engine/light_options.hpp"
#include "engine/module_options.hpp"
#include "engine/module_registry.hpp"
#include "engine/shadow_options.hpp"
#include "environment/atmosphere.hpp"

namespace polis {

struct RenderTargets;  // engine/render_targets.hpp
struct VulkanContext;  // engine/vulkan_context.hpp
struct GpuContext;     // engine/render_module.hpp
class RenderModule;    // engine/render_module.hpp

struct DeviceOptions {
  bool validate = false;  // enable VK_LAYER_KHRONOS_validation + debug messenger
  std::string gpu_name;   // substring of the device name; empty: discrete > integrated > CPU
  // Instance extensions a window system needs for its surface (glfwGetRequiredInstanceExtensions);
  // non-empty also enables VK_KHR_swapchain on the device. Empty: headless, no WSI at all.
  std::vector<std::string> window_extensions;
  // > 0: the device acts as if it had only this much memory (blocks taken from the driver);
  // beyond it allocations fail with GpuMemoryExhausted (engine/memory.hpp). 0: the device's.
  uint64_t memory_limit_bytes = 0;
};

// Camera in the local frame. heading: compass degrees (0 = looking north, 90 = east);
// pitch: degrees above the horizon (negative looks down). Reversed-Z, infinite far plane.
struct Camera {
  glm::dvec3 position{0};
  double heading_deg = 0;
  double pitch_deg = -30;
  double fov_deg = 60;  // vertical
  double near_m = 0.5;
};

struct FrameOptions {
  uint32_t width = 1280;
  uint32_t height = 720;
  bool prepass = true;  // false: no depth pass, colour pass with GREATER + writes (comparison mode)
  // GPU-driven frustum culling of buildings, walls, terrain chunks and instances (a compute
  // pass writes the indirect draws both passes consume); frames equal unculled ones pixel for
  // pixel (tests/image/cull_render_test.cpp). false (`--no-cull`, for comparison): everything
  // drawn, at full detail, with no compute pass; FrameResult::culling then reports everything
  // drawn.
  bool cull = true;
  // With cull: instanced meshes and buildings switch to their simplified levels by distance
  // (InstancedMesh::lod_distances_m, building_lod_distances_m). false: level 0 everywhere
  // (culling alone, for tests).
  bool lod = true;
  // Buildings (roofs and floors; walls are facades) draw their simplified levels 1 and 2
  // (engine/range_lod.hpp, built at upload) beyond these distances, eye to a building's bounds.
  float building_lod_distances_m[2] = {600, 1500};
  bool pipeline_statistics = false;  // fragment invocations per pass + shaded-fragment count
  // Options owned by modules, by type (engine/module_options.hpp), e.g. FacadeFrameOptions.
  ModuleOptions modules;
  // The fill-limit reference of polis bench: the depth prepass of every module, then one
  // trivial full-screen shade instead of the colour pass (needs prepass); the image is grey.
  bool fill_reference = false;
  // 0 day .. 1 night: dims the sun, the sky and the ambient light and lights windows (the
  // share lit follows local_hour: rising through the evening, thinning after midnight).
  float night = 0;
  float local_hour = 12;
  int weekday = 0;  // 0 Monday .. 6 Sunday: shops' opening_hours switch their lights
  // Local lights (Renderer::setLights): clustered Forward+, brute force or none; the grid.
  LightMode lights = LightMode::Clustered;
  ClusterGrid clusters;
  bool read_clusters = false;  // FrameResult::clusters: the build pass's lists (clustered only)
  glm::vec3 sun_direction{0.4f, -0.5f, 0.75f};  // towards the sun, local frame, normalised inside
  // Cascaded sun shadow maps (engine/shadow_cascades.hpp); skipped at night, with the sun below
  // the horizon, for the fill reference and when a module asks (RenderModule::frameRequests).
  ShadowOptions shadows;
  // Sun, moon and weather (apps/environment_args.hpp): when set, the light, ambient and haze
  // come from it pre-exposed (sun_direction and the night dimming above are ignored for
  // lighting; night and local_hour still light the windows), and the sky pass draws the sky,
  // clouds and rain. Unset: the fixed daylight look of scene_look.hpp and a flat sky colour.
  std::optional<AtmosphereState> atmosphere;
};

struct PassTiming {
  std::string name;  // "depth", "color", ...
  double ms = 0;
};

// Pieces of geometry a module culled in one frame, read back from the GPU after it.
struct CullCount {
  std::string name;  // e.g. "terrain chunks"
  uint32_t drawn = 0;
  uint32_t total = 0;
  // Drawn per distance level (instanced meshes and buildings; others draw everything at level 0).
  uint32_t drawn_per_level[3] = {0, 0, 0};
  // Buildings: indices (3 per triangle) of what was drawn, at the levels drawn.
  uint64_t indices_drawn = 0;
};

struct ModuleStatistic {
  std::string name;
  uint64_t value = 0;
};

struct FrameResult {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;                // sRGB-encoded RGBA8, row-major, top row first
  std::vector<PassTiming> timings;          // GPU timestamps per pass
  uint64_t depth_fragment_invocations = 0;  // when pipeline_statistics
  uint64_t color_fragment_invocations = 0;  // when pipeline_statistics
  uint64_t covered_pixels = 0;              // pixels with geometry (depth != clear)
  // When pipeline_statistics: fragments the colour pass actually shaded, counted by the shaders
  // (early depth test passed, helpers excluded). Unlike the pipeline statistic it shows the
  // prepass's effect on every device: lavapipe's statistic counts rasterised fragments.
  uint64_t color_shaded_fragments = 0;
  // Figures modules measured this frame, named "<module>.<figure>" by the module that owns
  // them (RenderModule::reportStatistics), in module order; e.g. the facade module's
  // "facade.evaluations" (kFacadeEvaluations in engine/modules/facade_module.hpp).
  std::vector<ModuleStatistic> statistics;
  std::vector<CullCount> culling;  // per module that culls, in module order
  uint32_t lights_on = 0;          // local lights switched on and shaded this frame
  ClusterReadback clusters;        // when read_clusters

  // The module statistic called `name`; 0 when no module reported it this frame.
  uint64_t statistic(std::string_view name) const {
    for (const ModuleStatistic& s : statistics)
      if (s.name == name) return s.value;
    return 0;
  }
};

// Device memory by what it holds (engine/memory.hpp MemoryKind), in bytes requested.
struct GpuMemoryReport {
  struct Kind {
    std::string name;  // buildings, terrain, ground_layers, instances, staging, targets, other
    uint64_t live_bytes = 0;
    uint64_t peak_bytes = 0;
  };
  std::vector<Kind> kinds;
  uint64_t peak_total_bytes = 0;  // peak of the sum over kinds
  uint64_t block_bytes = 0;       // reserved from the driver in 64 MiB blocks
};

class Renderer {
 public:
  // Aborts with a message on failure (no usable device, validation requested but missing).
  static std::unique_ptr<Renderer> create(const DeviceOptions& options);
  virtual ~Renderer() = default;

  virtual std::string deviceName() const = 0;
  // The scene's local lights, copied; each frame shades those `on` switches on at
  // FrameOptions::night, local_hour and weekday (no switch: all). `extra` lights are always
  // on (benchmarks' synthetic lights). Replaces the previous lights.
  virtual void setLights(std::span<const Light> lights, LightSwitch on = {},
                         std::span<const Light> extra = {}) = 0;
  virtual FrameResult render(const Camera& camera, const FrameOptions& options) = 0;
  // Host wait until every staged upload has reached device memory. Frames never need it (they
  // wait on the GPU); benchmarks call it to time "imported to GPU-resident".
  virtual void finishUploads() = 0;
  virtual GpuMemoryReport gpuMemory() const = 0;
  // Validation messages (warnings + errors) seen so far; tests require 0.
  virtual uint32_t validationMessageCount() const = 0;
  // For a window sink on the same device (engine/window_surface.hpp): the Vulkan core, and the
  // targets the last render() drew, colour left in TRANSFER_SRC_OPTIMAL; the next render()
  // may recreate them (size change) and its first barrier waits for COPY-stage readers only.
  virtual VulkanContext& vulkanContext() = 0;
  virtual const RenderTargets& renderTargets() const = 0;

  // A render module of type T: created with T(GpuContext&) on first use and placed in draw
  // order by its one registration line, `static constexpr ModuleRegistration kRegistration`;
  // its data reaches it through T's own methods (the engine's: BuildingsModule, FacadeModule,
  // FlatGroundModule, TerrainModule, GroundLayersModule, InstancesModule in engine/modules/),
  // so no module has a setter here. Kept until removeModule(T::kRegistration.name).
  template <typename T>
  T& module();
  // The module called `name`, or nullptr.
  virtual RenderModule* findModule(std::string_view name) = 0;
  // Places `module` by `registration`, replacing the one of that name; returns it.
  virtual RenderModule& addModule(const ModuleRegistration& registration,
                                  std::unique_ptr<RenderModule> module) = 0;
  virtual void removeModule(std::string_view name) = 0;
  // What modules are created with; outlives them.
  virtual GpuContext& gpuContext() = 0;
};

template <typename T>
T& Renderer::module() {
  if (RenderModule* existing = findModule(T::kRegistration.name)) return static_cast<T&>(*existing);
  return static_cast<T&>(addModule(T::kRegistration, std::make_unique<T>(gpuContext())));
}

}  // namespace polis
