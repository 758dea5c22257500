#pragma once
// CPU reference of the cluster math in shaders/shared/clusters.glsl: the same boxes and tests,
// for checking the GPU's light lists and for tools. Cluster space is view space with positive
// depth (x right, y up, d distance along the view axis).
#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "engine/light_options.hpp"
#include "shaders/shared/frame_data.h"
#include "shaders/shared/light_data.h"

namespace polis {

struct Camera;

// FrameUniforms::view, projection and clusters for a camera, aspect ratio and grid.
void setClusterUniforms(gpu::FrameUniforms& uniforms, const Camera& camera, double aspect,
                        const ClusterGrid& grid);

struct ClusterBox {
  glm::vec3 lo, hi;
};

// Box around cluster (x, y, slice), as clusterBox() in clusters.glsl.
ClusterBox clusterBox(const gpu::FrameUniforms& uniforms, glm::uvec3 cluster);
glm::vec3 toClusterSpace(const gpu::FrameUniforms& uniforms, glm::vec3 world);
bool sphereTouchesBox(glm::vec3 centre, float radius, const ClusterBox& box);

// The clusters a sphere may touch, as the build pass bounds them: tiles from the projection of
// its box, slices from its depth range. False when it is wholly off screen or behind the eye.
bool sphereClusterRange(const gpu::FrameUniforms& uniforms, glm::vec3 centre, float radius,
                        glm::uvec3& first, glm::uvec3& last);

// The cluster a world point falls in (the one a fragment there reads); false off screen or
// nearer than the near plane. `margin` (0..0.5 of a tile or slice) also fails points that
// close to a cluster boundary, where float rounding may pick either neighbour.
bool clusterOfPoint(const gpu::FrameUniforms& uniforms, glm::vec3 world, float margin,
                    uint32_t& cluster);

// For every cluster, the lights whose sphere (range scaled by radius_scale) touches its box
// within the sphere's cluster range, by testing every pair: the reference the GPU's lists are
// compared with.
std::vector<std::vector<uint32_t>> referenceClusterLists(const gpu::FrameUniforms& uniforms,
                                                         std::span<const gpu::GpuLight> lights,
                                                         float radius_scale = 1.0f);

}  // namespace polis
