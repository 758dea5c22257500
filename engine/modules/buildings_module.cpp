#include "engine/modules/buildings_module.hpp"

#include <glm/common.hpp>

#include "engine/modules/static_mesh_module.hpp"

namespace polis {
namespace {

StaticMeshModule& meshes(RenderModule* content) { return static_cast<StaticMeshModule&>(*content); }

}  // namespace

void GrowingBounds::add(const glm::vec3& p) {
  min = glm::min(min, p);
  max = glm::max(max, p);
}

void BuildingsModule::clear() {
  replace(createStaticMeshModule(gpu_, kRegistration.name.data(), "mesh.frag",
                                 kRegistration.name.data(), {}, {}, 3));
  bounds_ = {};
}

void BuildingsModule::append(const MeshInput& mesh) {
  if (empty()) clear();
  const MemoryKindScope kind(gpu_.allocator, MemoryKind::Buildings);
  meshes(content()).append(mesh.vertices, mesh.indices, mesh.objects);
  for (const MeshVertex& v : mesh.vertices) bounds_.add(v.position);
}

uint64_t BuildingsModule::setPiece(uint64_t key, const MeshInput& mesh) {
  if (empty()) clear();
  const MemoryKindScope kind(gpu_.allocator, MemoryKind::Buildings);
  const VkDeviceSize before = gpu_.allocator.allocated_bytes[static_cast<int>(MemoryKind::Buildings)];
  meshes(content()).setPiece(key, mesh.vertices, mesh.indices, mesh.objects);
  for (const MeshVertex& v : mesh.vertices) bounds_.add(v.position);
  return gpu_.allocator.allocated_bytes[static_cast<int>(MemoryKind::Buildings)] - before;
}

void BuildingsModule::removePiece(uint64_t key) {
  if (!empty()) meshes(content()).removePiece(key);
}

}  // namespace polis
