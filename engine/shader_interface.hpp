#pragma once
// C++ side of the structs and layouts shared with GLSL (shaders/shared/*.h): static_asserts
// keep both languages in agreement, and the vertex input description derives from the same header.
#include <vulkan/vulkan.h>

#include <cstddef>
#include <vector>

#include "engine/input/mesh.hpp"
#include "shaders/shared/facade_layout.h"
#include "shaders/shared/frame_data.h"
#include "shaders/shared/instance_layout.h"
#include "shaders/shared/light_data.h"
#include "shaders/shared/vertex_layout.h"

namespace polis {

static_assert(sizeof(gpu::FrameUniforms) == 320, "FrameUniforms: std140 size changed, update GLSL");
static_assert(offsetof(gpu::FrameUniforms, weather) == 304);
static_assert(offsetof(gpu::FrameUniforms, view_proj) == 0);
static_assert(offsetof(gpu::FrameUniforms, camera_position) == 64);
static_assert(offsetof(gpu::FrameUniforms, sun_direction) == 80);
static_assert(offsetof(gpu::FrameUniforms, sun_colour) == 96);
static_assert(offsetof(gpu::FrameUniforms, sky_colour) == 112);
static_assert(offsetof(gpu::FrameUniforms, ground_colour) == 128);
static_assert(offsetof(gpu::FrameUniforms, haze_colour) == 144);
static_assert(offsetof(gpu::FrameUniforms, viewport) == 160);
static_assert(offsetof(gpu::FrameUniforms, flags) == 176);
static_assert(offsetof(gpu::FrameUniforms, view) == 192);
static_assert(offsetof(gpu::FrameUniforms, projection) == 256);
static_assert(offsetof(gpu::FrameUniforms, clusters) == 272);
static_assert(offsetof(gpu::FrameUniforms, lights) == 288);
static_assert(sizeof(gpu::GpuLight) == 48, "GpuLight: std430 size changed, update GLSL");
static_assert(sizeof(gpu::FrameCounters) == 16);
static_assert(offsetof(gpu::FrameCounters, shaded_fragments) == 0);

static_assert(sizeof(gpu::InstanceData) == 32);

static_assert(sizeof(gpu::FacadeInstance) == 80, "FacadeInstance: update facade_layout.h");
static_assert(offsetof(gpu::FacadeInstance, end) == 16);
static_assert(offsetof(gpu::FacadeInstance, colour) == 32);
static_assert(offsetof(gpu::FacadeInstance, ids) == 48);
static_assert(offsetof(gpu::FacadeInstance, entrances) == 64);
static_assert(offsetof(gpu::InstanceData, shape) == 16);

static_assert(sizeof(MeshVertex) == 48);
static_assert(sizeof(MeshVertex) == gpu::kVertexStride);
static_assert(offsetof(MeshVertex, position) == gpu::kVertexPositionOffset);
static_assert(offsetof(MeshVertex, normal) == gpu::kVertexNormalOffset);
static_assert(offsetof(MeshVertex, colour) == gpu::kVertexColourOffset);
static_assert(offsetof(MeshVertex, facade_uv) == gpu::kVertexFacadeUvOffset);
static_assert(offsetof(MeshVertex, building) == gpu::kVertexBuildingOffset);

struct VertexInput {
  std::vector<VkVertexInputBindingDescription> bindings;
  std::vector<VkVertexInputAttributeDescription> attributes;
};

// MeshVertex in binding 0, locations as in vertex_layout.h.
VertexInput cityVertexInput();
// MeshVertex position, normal and colour at binding 0 plus gpu::InstanceData at
// gpu::kInstanceBinding, stepped per instance (shaders/instanced.vert).
VertexInput instancedVertexInput();

}  // namespace polis
