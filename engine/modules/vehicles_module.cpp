#include "engine/modules/vehicles_module.hpp"

namespace polis {

void VehiclesModule::set(std::span<const InstancedMesh> meshes) {
  const MemoryKindScope kind(gpu_.allocator, MemoryKind::Instances);
  replace(meshes.empty() ? nullptr : createInstancedModule(gpu_, name(), meshes));
}

}  // namespace polis
