// Clustered Forward+: the view frustum split into screen tiles x exponential depth slices.
// The build pass (light_clusters.comp, which defines POLIS_CLUSTER_BUILD) lists the lights
// touching each cluster; colour shaders read their fragment's list (lighting.glsl).
// engine/cluster_math.cpp is the CPU reference of the same math: keep the two alike.
//
// Cluster space is view space with positive depth: (x right, y up, d = distance along the
// view axis). Reversed-Z infinite projection: window depth = near / d.
#ifndef POLIS_CLUSTERS_GLSL
#define POLIS_CLUSTERS_GLSL

#include "frame_bindings.glsl"
#include "light_data.h"

#ifdef POLIS_CLUSTER_BUILD
#define POLIS_CLUSTER_ACCESS
#else
#define POLIS_CLUSTER_ACCESS readonly
#endif

layout(set = kFrameSet, binding = kLightsBinding, std430) readonly buffer LightBlock {
  GpuLight lights[];
};
layout(set = kFrameSet, binding = kClusterCountsBinding, std430) POLIS_CLUSTER_ACCESS
    buffer ClusterCountBlock {
  uint cluster_counts[];
};
layout(set = kFrameSet, binding = kClusterIndicesBinding, std430) POLIS_CLUSTER_ACCESS
    buffer ClusterIndexBlock {
  uint cluster_indices[];
};

// The last slice reaches to infinity; this stands in for it in box arithmetic.
const float kClusterFarDepth = 1.0e7;

float clusterNear() { return frame.projection.z; }

float sliceNearDepth(uint k) { return clusterNear() * exp(float(k) / frame.projection.w); }
float sliceFarDepth(uint k) {
  return k + 1u >= frame.clusters.z ? kClusterFarDepth : sliceNearDepth(k + 1u);
}
uint sliceOfDepth(float d) {
  float s = floor(log(max(d, clusterNear()) / clusterNear()) * frame.projection.w);
  return uint(clamp(s, 0.0, float(frame.clusters.z - 1u)));
}

uint clusterIndex(uvec3 c) { return (c.z * frame.clusters.y + c.y) * frame.clusters.x + c.x; }

// Normalised device x (right) and y (down) of tile edges.
float tileEdgeX(uint i) { return -1.0 + 2.0 * float(i) / float(frame.clusters.x); }
float tileEdgeY(uint j) { return -1.0 + 2.0 * float(j) / float(frame.clusters.y); }

// Axis-aligned box around the frustum piece of cluster c, in cluster space.
void clusterBox(uvec3 c, out vec3 lo, out vec3 hi) {
  float d0 = sliceNearDepth(c.z), d1 = sliceFarDepth(c.z);
  float x0 = tileEdgeX(c.x) / frame.projection.x, x1 = tileEdgeX(c.x + 1u) / frame.projection.x;
  // ndc y points down, view y up.
  float y0 = -tileEdgeY(c.y + 1u) / frame.projection.y, y1 = -tileEdgeY(c.y) / frame.projection.y;
  lo = vec3(min(x0 * d0, x0 * d1), min(y0 * d0, y0 * d1), d0);
  hi = vec3(max(x1 * d0, x1 * d1), max(y1 * d0, y1 * d1), d1);
}

bool sphereTouchesBox(vec3 centre, float radius, vec3 lo, vec3 hi) {
  vec3 q = clamp(centre, lo, hi) - centre;
  return dot(q, q) <= radius * radius;
}

// World position -> cluster space.
vec3 toClusterSpace(vec3 world) {
  vec3 v = (frame.view * vec4(world, 1.0)).xyz;
  return vec3(v.x, v.y, -v.z);
}

#endif
