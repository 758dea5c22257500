#version 450
// One triangle over the whole target at depth 0 (infinity in reversed-Z): with depth test EQUAL
// it covers exactly the pixels no geometry wrote, so the sky is shaded once per sky pixel.
#extension GL_GOOGLE_include_directive : require

#include "shared/sky_data.h"

layout(set = kSkySet, binding = kSkyUniformsBinding, std140) uniform SkyBlock { SkyUniforms sky; };

layout(location = 0) out vec3 out_ray;

void main() {
  vec2 ndc = vec2(float((gl_VertexIndex << 1) & 2), float(gl_VertexIndex & 2)) * 2.0 - 1.0;
  gl_Position = vec4(ndc, 0.0, 1.0);
  // A point on the near plane (depth 1) minus the camera would do; the far point at depth 0 is
  // at infinity (w = 0) and its xyz is the ray direction itself.
  vec4 far_point = sky.inverse_view_proj * vec4(ndc, 0.0, 1.0);
  out_ray = far_point.xyz;
}
