#pragma once
// Walls: one instanced quad per wall (engine/input/walls.hpp), drawn without vertex buffers (facade.vert). The
// depth prepass draws the plain quads; the colour pass shades each visible pixel once, either
// flat (facade_flat.frag) or with a facade grammar compiled at run time. With culling, both
// passes draw the walls the frame's cull pass kept (engine/gpu_cull.hpp), compacted in order.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "engine/input/detail_mesh.hpp"
#include "engine/input/image.hpp"
#include "engine/input/walls.hpp"
#include "engine/module_registry.hpp"
#include "engine/modules/buildings_module.hpp"
#include "engine/modules/module_slot.hpp"
#include "engine/render_module.hpp"

namespace polis {

// The facade colour shader's specialization constant: the grammar its walls use; unset
// (kFacadeAnyGrammar), each wall picks its own.
inline constexpr uint32_t kFacadeGrammarConstantId = 0;
inline constexpr uint32_t kFacadeAnyGrammar = 0xFFFFFFFFu;

// The module's figures in FrameResult::statistics. With pipeline_statistics: grammar
// evaluations in the colour pass (flat walls: wall pixels), and the detail proxy volumes'
// fragments and evaluations (the extra shading conservative detail visibility costs).
// Always: detail meshes drawn (one per visible asset cell).
inline constexpr std::string_view kFacadeEvaluations = "facade.evaluations";
inline constexpr std::string_view kFacadeProxyFragments = "facade.proxy_fragments";
inline constexpr std::string_view kFacadeProxyEvaluations = "facade.proxy_evaluations";
inline constexpr std::string_view kFacadeDetailInstances = "facade.detail_instances";

// The facade module's per-frame options, in FrameOptions::modules.
struct FacadeFrameOptions {
  // Grammar facades write terminal ids (red = id & 255, green = id >> 8) instead of colours,
  // and the frame draws no sun shadows: for tests comparing the GPU evaluation with grammar/'s
  // CPU evaluator.
  bool terminal_ids = false;
  // Grammar facades with detail meshes: proxy volumes also ask for protruding detail whose wall
  // is not on screen (silhouettes, the image's edge). false: only visible wall pixels ask.
  bool detail_proxies = true;
  // false: walls drawn flat this frame although a grammar shader is set (no detail either),
  // so a benchmark can alternate grammar and flat frames without rebuilding pipelines.
  bool grammars = true;
};

// The walls and their shaders, as one content of the facade module (below).
class FacadeWalls : public RenderModule {
 public:
  // Uploads one piece of walls through gpu.staging without waiting (a streamed city arrives in
  // pieces; each is its own buffer and draw).
  virtual void append(const WallsInput& walls) = 0;
  // Keyed pieces (a city tile): replaces the piece called `key` in its place, or removes it when
  // it holds no wall. Old buffers go once the staging timeline passed their copies.
  virtual void setPiece(uint64_t key, const WallsInput& walls) = 0;
  virtual void removePiece(uint64_t key) = 0;
  // Replaces the colour shader: SPIR-V of a fragment shader with facade_inputs.glsl's inputs
  // and the frame set's layout. An empty span restores the flat shader. Walls of bin b are
  // drawn with the shader's specialization constant kFacadeGrammarConstantId set to
  // grammar_for_bin[b], so each pipeline holds one grammar's code (a GPU runs only the taken
  // branch of a grammar switch, a CPU device runs every branch); walls of bins beyond the
  // table, and every wall when it is empty, use the unspecialized shader.
  virtual void setColorShader(std::span<const uint32_t> fragment_spirv,
                              std::span<const uint32_t> grammar_for_bin = {}) = 0;
  // Proxy volumes for protruding detail (shaders/facade_proxy.vert + a fragment shader composed
  // like the colour shader, runtime/facade_proxy.frag): the slab `depth_m` out of each wall
  // within `lod_m` of the eye. An empty span: none (detail only where its wall is visible).
  virtual void setProxyShader(std::span<const uint32_t> fragment_spirv, float depth_m,
                              float lod_m) = 0;
  virtual uint64_t facadeCount() const = 0;
  // Detail meshes for the grammar's assets: assets[i] is asset id i + 1; nullptr: absent.
  virtual void setDetailAssets(std::span<const DetailMesh* const> assets) = 0;
  // The sign icon atlas the grammar shaders sample (a transparent texel until given).
  virtual void setSignAtlas(const ImageRgba8& atlas) = 0;
  // Detail instances the last frame asked for (0 without grammar shader or assets).
  virtual uint32_t lastDetailInstances() const = 0;
  // The far LOD baked from asset `id` (engine/modules/facade_textures.hpp), mip 0 as RGBA8.
  virtual std::vector<uint8_t> bakedDetailAsset(uint32_t id) = 0;
};

// gpu must outlive the module.
std::unique_ptr<FacadeWalls> createFacadeWalls(GpuContext& gpu);

// The registered facade module: its walls are replaced whole by clear() (a new city) while
// the shaders, the sign atlas and the detail assets it was given stay.
class FacadeModule final : public ModuleSlot {
 public:
  static constexpr ModuleRegistration kRegistration{"facades", draw_order::kFacades};
  explicit FacadeModule(GpuContext& gpu) : ModuleSlot(gpu, kRegistration.name.data()) {}
  // Drops every wall.
  void clear();
  // As FacadeWalls's, after a clear() when there are no walls yet.
  void append(const WallsInput& walls);
  // Returns the device bytes allocated for the piece.
  uint64_t setPiece(uint64_t key, const WallsInput& walls);
  void removePiece(uint64_t key);
  // See FacadeWalls; each takes effect at once and stays across clear(). Empty spans: the flat
  // shader, no proxies.
  void setColorShader(std::span<const uint32_t> fragment_spirv,
                      std::span<const uint32_t> grammar_for_bin = {});
  void setProxyShader(std::span<const uint32_t> fragment_spirv, float depth_m, float lod_m);
  void setSignAtlas(const ImageRgba8& atlas);
  // Copied: assets[i] is asset id i + 1, nullptr when absent.
  void setDetailAssets(std::span<const DetailMesh* const> assets);
  // The far LOD baked from asset `id` (1-based); empty before any wall was given. For tests.
  std::vector<uint8_t> bakedDetailAsset(uint32_t id);
  // The walls' corners given since the last clear().
  const GrowingBounds& bounds() const { return bounds_; }

 private:
  FacadeWalls* currentWalls() const;  // nullptr while empty
  FacadeWalls& walls();              // created empty when needed
  void applyDetailAssets();
  void addBounds(const WallsInput& input);

  std::vector<uint32_t> color_spirv_;  // empty: flat walls
  std::vector<uint32_t> grammar_for_bin_;
  std::optional<ImageRgba8> sign_atlas_;
  std::vector<uint32_t> proxy_spirv_;  // empty: no detail proxy volumes
  float proxy_depth_m_ = 0, proxy_lod_m_ = 0;
  std::vector<DetailMesh> detail_assets_;  // by asset id - 1; no index: absent
  GrowingBounds bounds_;
};

}  // namespace polis
