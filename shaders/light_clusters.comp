#version 450
// Light -> cluster assignment, one invocation per light: the light's sphere (its range about
// its position) is bounded in tiles and slices, then tested exactly against the box of every
// cluster in that range and appended to the lists it touches. Counts were cleared before.
#extension GL_GOOGLE_include_directive : require

#define POLIS_CLUSTER_BUILD
#include "shared/clusters.glsl"

layout(local_size_x = kClusterBuildGroupSize) in;

// Tile index of normalised device coordinate v over n tiles, clamped to the screen.
uint tileOf(float v, uint n) { return uint(clamp(floor((v + 1.0) * 0.5 * float(n)), 0.0, float(n - 1u))); }

void main() {
  uint index = gl_GlobalInvocationID.x;
  if (index >= frame.lights.x) return;
  GpuLight light = lights[index];
  vec3 c = toClusterSpace(light.position_range.xyz);
  float r = light.position_range.w;
  float near = clusterNear();
  if (c.z + r < near) return;  // wholly behind the near plane
  float d_lo = max(c.z - r, near), d_hi = c.z + r;
  // The sphere's bounding box projects within the extremes of its corners' projections
  // (x / d is monotonic in x and d over a box in front of the eye).
  float nx0 = min((c.x - r) / d_lo, (c.x - r) / d_hi) * frame.projection.x;
  float nx1 = max((c.x + r) / d_lo, (c.x + r) / d_hi) * frame.projection.x;
  float ny0 = -max((c.y + r) / d_lo, (c.y + r) / d_hi) * frame.projection.y;  // ndc y down
  float ny1 = -min((c.y - r) / d_lo, (c.y - r) / d_hi) * frame.projection.y;
  if (nx1 < -1.0 || nx0 > 1.0 || ny1 < -1.0 || ny0 > 1.0) return;
  uvec3 first = uvec3(tileOf(nx0, frame.clusters.x), tileOf(ny0, frame.clusters.y), sliceOfDepth(d_lo));
  uvec3 last = uvec3(tileOf(nx1, frame.clusters.x), tileOf(ny1, frame.clusters.y), sliceOfDepth(d_hi));
  uint capacity = frame.clusters.w;
  for (uint z = first.z; z <= last.z; ++z)
    for (uint y = first.y; y <= last.y; ++y)
      for (uint x = first.x; x <= last.x; ++x) {
        uvec3 cell = uvec3(x, y, z);
        vec3 lo, hi;
        clusterBox(cell, lo, hi);
        if (!sphereTouchesBox(c, r, lo, hi)) continue;
        uint cluster = clusterIndex(cell);
        uint slot = atomicAdd(cluster_counts[cluster], 1u);
        // Past capacity the count still grows, so overflow shows in the counts read back.
        if (slot < capacity) cluster_indices[cluster * capacity + slot] = index;
      }
}
