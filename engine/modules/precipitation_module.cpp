#include "engine/modules/precipitation_module.hpp"

#include <algorithm>

#include "engine/modules/atmosphere_module.hpp"

namespace polis {
namespace {

// Streaks at full intensity within kPrecipitationBoxM of the camera (precipitation.vert): dense
// enough to read as rain at street level, cheap enough for lavapipe (6 vertices each).
constexpr uint32_t kMaxStreaks = 12000;

class PrecipitationModule final : public AtmosphereModule {
 public:
  explicit PrecipitationModule(GpuContext& gpu) : AtmosphereModule(gpu) {
    pipeline_ = createAtmospherePipeline(gpu, block_, "precipitation.vert", "precipitation.frag",
                                         VK_COMPARE_OP_GREATER_OR_EQUAL, true);
  }
  const char* name() const override { return "precipitation"; }
  void color(PassContext&) override {}
  void transparent(PassContext& pass) override { draw(pass, streaks_ * 6); }

 private:
  void adjust(gpu::SkyUniforms& u) override {
    const float amount = std::clamp(std::max(u.precipitation.x, u.precipitation.y), 0.0f, 1.0f);
    streaks_ = uint32_t(amount * kMaxStreaks);
    u.precipitation.z = float(streaks_);
  }
  uint32_t streaks_ = 0;
};

}  // namespace

std::unique_ptr<RenderModule> createPrecipitationModule(GpuContext& gpu) {
  return std::make_unique<PrecipitationModule>(gpu);
}

}  // namespace polis
