#pragma once
// Road vehicles (cars, vans, buses, trucks, bicycles): instanced models like the trees, one
// draw per model, culled and simplified by distance (instanced_module.hpp). The placements are
// replaced whole each time the traffic moves.
#include <span>

#include "engine/module_registry.hpp"
#include "engine/modules/instanced_module.hpp"
#include "engine/modules/module_slot.hpp"

namespace polis {

class VehiclesModule final : public ModuleSlot {
 public:
  static constexpr ModuleRegistration kRegistration{"vehicles", draw_order::kVehicles};
  explicit VehiclesModule(GpuContext& gpu) : ModuleSlot(gpu, kRegistration.name.data()) {}
  // Every vehicle model with its placements; an empty span removes them.
  void set(std::span<const InstancedMesh> meshes);
};

}  // namespace polis
