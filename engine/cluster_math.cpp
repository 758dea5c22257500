#include "engine/cluster_math.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "engine/camera.hpp"

namespace polis {
namespace {

constexpr float kClusterFarDepth = 1.0e7f;  // as in clusters.glsl

float sliceNearDepth(const gpu::FrameUniforms& u, uint32_t k) {
  return u.projection.z * std::exp(float(k) / u.projection.w);
}
float sliceFarDepth(const gpu::FrameUniforms& u, uint32_t k) {
  return k + 1 >= u.clusters.z ? kClusterFarDepth : sliceNearDepth(u, k + 1);
}
float tileEdge(uint32_t i, uint32_t n) { return -1.0f + 2.0f * float(i) / float(n); }
uint32_t sliceOfDepth(const gpu::FrameUniforms& u, float d) {
  const float s = std::floor(std::log(std::max(d, u.projection.z) / u.projection.z) * u.projection.w);
  return uint32_t(std::clamp(s, 0.0f, float(u.clusters.z - 1)));
}
uint32_t tileOf(float v, uint32_t n) {
  return uint32_t(std::clamp(std::floor((v + 1.0f) * 0.5f * float(n)), 0.0f, float(n - 1)));
}

}  // namespace

void setClusterUniforms(gpu::FrameUniforms& uniforms, const Camera& camera, double aspect,
                        const ClusterGrid& grid) {
  uniforms.view = glm::mat4(viewMatrix(camera));
  const glm::dmat4 projection = reversedInfiniteProjection(camera.fov_deg, aspect, camera.near_m);
  const double near_m = camera.near_m;
  const double far_m = std::max<double>(grid.far_m, near_m * 2);
  uniforms.projection = glm::vec4(float(projection[0][0]), float(-projection[1][1]), float(near_m),
                                  float(grid.slices / std::log(far_m / near_m)));
  uniforms.clusters = glm::uvec4(grid.tiles_x, grid.tiles_y, grid.slices, grid.max_lights_per_cluster);
}

ClusterBox clusterBox(const gpu::FrameUniforms& u, glm::uvec3 c) {
  const float d0 = sliceNearDepth(u, c.z), d1 = sliceFarDepth(u, c.z);
  const float x0 = tileEdge(c.x, u.clusters.x) / u.projection.x;
  const float x1 = tileEdge(c.x + 1, u.clusters.x) / u.projection.x;
  const float y0 = -tileEdge(c.y + 1, u.clusters.y) / u.projection.y;
  const float y1 = -tileEdge(c.y, u.clusters.y) / u.projection.y;
  return {{std::min(x0 * d0, x0 * d1), std::min(y0 * d0, y0 * d1), d0},
          {std::max(x1 * d0, x1 * d1), std::max(y1 * d0, y1 * d1), d1}};
}

glm::vec3 toClusterSpace(const gpu::FrameUniforms& u, glm::vec3 world) {
  const glm::vec4 v = u.view * glm::vec4(world, 1.0f);
  return {v.x, v.y, -v.z};
}

bool sphereTouchesBox(glm::vec3 centre, float radius, const ClusterBox& box) {
  const glm::vec3 q = glm::clamp(centre, box.lo, box.hi) - centre;
  return glm::dot(q, q) <= radius * radius;
}

bool sphereClusterRange(const gpu::FrameUniforms& u, glm::vec3 c, float r, glm::uvec3& first,
                        glm::uvec3& last) {
  const float near = u.projection.z;
  if (c.z + r < near) return false;
  const float d_lo = std::max(c.z - r, near), d_hi = c.z + r;
  const float nx0 = std::min((c.x - r) / d_lo, (c.x - r) / d_hi) * u.projection.x;
  const float nx1 = std::max((c.x + r) / d_lo, (c.x + r) / d_hi) * u.projection.x;
  const float ny0 = -std::max((c.y + r) / d_lo, (c.y + r) / d_hi) * u.projection.y;
  const float ny1 = -std::min((c.y - r) / d_lo, (c.y - r) / d_hi) * u.projection.y;
  if (nx1 < -1 || nx0 > 1 || ny1 < -1 || ny0 > 1) return false;
  first = {tileOf(nx0, u.clusters.x), tileOf(ny0, u.clusters.y), sliceOfDepth(u, d_lo)};
  last = {tileOf(nx1, u.clusters.x), tileOf(ny1, u.clusters.y), sliceOfDepth(u, d_hi)};
  return true;
}

bool clusterOfPoint(const gpu::FrameUniforms& u, glm::vec3 world, float margin, uint32_t& cluster) {
  const glm::vec3 p = toClusterSpace(u, world);
  if (p.z <= u.projection.z) return false;
  const float nx = p.x / p.z * u.projection.x, ny = -p.y / p.z * u.projection.y;
  if (std::abs(nx) >= 1 || std::abs(ny) >= 1) return false;
  const float tx = (nx + 1) * 0.5f * float(u.clusters.x), ty = (ny + 1) * 0.5f * float(u.clusters.y);
  const float s = std::log(p.z / u.projection.z) * u.projection.w;
  const auto near_edge = [&](float v) { return std::abs(v - std::round(v)) < margin; };
  if (near_edge(tx) || near_edge(ty) || (s < float(u.clusters.z - 1) && near_edge(s))) return false;
  cluster = (sliceOfDepth(u, p.z) * u.clusters.y + tileOf(ny, u.clusters.y)) * u.clusters.x +
            tileOf(nx, u.clusters.x);
  return true;
}

std::vector<std::vector<uint32_t>> referenceClusterLists(const gpu::FrameUniforms& u,
                                                         std::span<const gpu::GpuLight> lights,
                                                         float radius_scale) {
  const uint32_t count = u.clusters.x * u.clusters.y * u.clusters.z;
  std::vector<std::vector<uint32_t>> lists(count);
  std::vector<glm::vec3> centres;
  centres.reserve(lights.size());
  for (const gpu::GpuLight& light : lights) centres.push_back(toClusterSpace(u, glm::vec3(light.position_range)));
  for (uint32_t z = 0; z < u.clusters.z; ++z)
    for (uint32_t y = 0; y < u.clusters.y; ++y)
      for (uint32_t x = 0; x < u.clusters.x; ++x) {
        const ClusterBox box = clusterBox(u, {x, y, z});
        auto& list = lists[(z * u.clusters.y + y) * u.clusters.x + x];
        for (uint32_t i = 0; i < lights.size(); ++i) {
          const float r = lights[i].position_range.w * radius_scale;
          glm::uvec3 first, last;
          if (!sphereClusterRange(u, centres[i], r, first, last)) continue;
          if (x < first.x || x > last.x || y < first.y || y > last.y || z < first.z || z > last.z) continue;
          if (sphereTouchesBox(centres[i], r, box)) list.push_back(i);
        }
      }
  return lists;
}

}  // namespace polis
