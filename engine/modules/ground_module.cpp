#include "engine/modules/ground_module.hpp"

#include <algorithm>
#include <array>

#include "engine/modules/static_mesh_module.hpp"
#include "engine/scene_look.hpp"

namespace polis {

std::unique_ptr<RenderModule> createGroundModule(GpuContext& gpu, const glm::vec3& bounds_min,
                                                 const glm::vec3& bounds_max) {
  const float extent = std::max(bounds_max.x - bounds_min.x, bounds_max.y - bounds_min.y);
  const float margin = std::max(kGroundMarginM, extent);
  const float x0 = bounds_min.x - margin, x1 = bounds_max.x + margin;
  const float y0 = bounds_min.y - margin, y1 = bounds_max.y + margin;
  const glm::vec3 up{0, 0, 1};
  auto corner = [&](float x, float y) {
    return MeshVertex{{x, y, kGroundZ}, up, kGroundAlbedo, {-1.0f, -1.0f}, kNoObject};
  };
  const std::array<MeshVertex, 4> vertices{corner(x0, y0), corner(x1, y0), corner(x1, y1),
                                           corner(x0, y1)};
  const std::array<uint32_t, 6> indices{0, 1, 2, 0, 2, 3};  // counter-clockwise seen from above
  return createStaticMeshModule(gpu, "ground", "ground.frag", nullptr, vertices, indices);
}

void FlatGroundModule::cover(const glm::vec3& bounds_min, const glm::vec3& bounds_max) {
  stale_ = stale_ || empty() || bounds_min != min_ || bounds_max != max_;
  min_ = bounds_min;
  max_ = bounds_max;
}

void FlatGroundModule::update() {
  if (stale_) {
    const MemoryKindScope kind(gpu_.allocator, MemoryKind::Terrain);
    replace(createGroundModule(gpu_, min_, max_));
    stale_ = false;
  }
  ModuleSlot::update();
}

}  // namespace polis
