#include "engine/shader_interface.hpp"

namespace polis {

VertexInput cityVertexInput() {
  VertexInput input;
  input.bindings.push_back({0, gpu::kVertexStride, VK_VERTEX_INPUT_RATE_VERTEX});
  input.attributes = {
      {gpu::kVertexPositionLocation, 0, VK_FORMAT_R32G32B32_SFLOAT, gpu::kVertexPositionOffset},
      {gpu::kVertexNormalLocation, 0, VK_FORMAT_R32G32B32_SFLOAT, gpu::kVertexNormalOffset},
      {gpu::kVertexColourLocation, 0, VK_FORMAT_R32G32B32_SFLOAT, gpu::kVertexColourOffset},
      {gpu::kVertexFacadeUvLocation, 0, VK_FORMAT_R32G32_SFLOAT, gpu::kVertexFacadeUvOffset},
      {gpu::kVertexBuildingLocation, 0, VK_FORMAT_R32_UINT, gpu::kVertexBuildingOffset},
  };
  return input;
}

VertexInput instancedVertexInput() {
  VertexInput input;
  input.bindings.push_back({0, gpu::kVertexStride, VK_VERTEX_INPUT_RATE_VERTEX});
  input.bindings.push_back(
      {gpu::kInstanceBinding, sizeof(gpu::InstanceData), VK_VERTEX_INPUT_RATE_INSTANCE});
  input.attributes = {
      {gpu::kVertexPositionLocation, 0, VK_FORMAT_R32G32B32_SFLOAT, gpu::kVertexPositionOffset},
      {gpu::kVertexNormalLocation, 0, VK_FORMAT_R32G32B32_SFLOAT, gpu::kVertexNormalOffset},
      {gpu::kVertexColourLocation, 0, VK_FORMAT_R32G32B32_SFLOAT, gpu::kVertexColourOffset},
      {gpu::kInstancePlacementLocation, gpu::kInstanceBinding, VK_FORMAT_R32G32B32A32_SFLOAT,
       offsetof(gpu::InstanceData, placement)},
      {gpu::kInstanceShapeLocation, gpu::kInstanceBinding, VK_FORMAT_R32G32B32A32_SFLOAT,
       offsetof(gpu::InstanceData, shape)},
  };
  return input;
}

}  // namespace polis
