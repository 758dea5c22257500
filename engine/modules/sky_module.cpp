#include "engine/modules/sky_module.hpp"

#include "engine/modules/atmosphere_module.hpp"

namespace polis {
namespace {

class SkyModule final : public AtmosphereModule {
 public:
  explicit SkyModule(GpuContext& gpu) : AtmosphereModule(gpu) {
    // EQUAL against the cleared depth 0: only where nothing was drawn. Without a prepass the
    // later opaque modules overwrite what the sky drew before them (it writes no depth).
    pipeline_ = createAtmospherePipeline(gpu, block_, "sky.vert", "sky.frag", VK_COMPARE_OP_EQUAL, false);
  }
  const char* name() const override { return "sky"; }
  void color(PassContext& pass) override { draw(pass, 3); }
};

}  // namespace

std::unique_ptr<RenderModule> createSkyModule(GpuContext& gpu) { return std::make_unique<SkyModule>(gpu); }

}  // namespace polis
