#version 450
// CityVertex geometry (buildings, ground). The depth prepass and the colour pass both run this
// shader so that depth is bit-identical and the colour pass can test EQUAL.
#extension GL_GOOGLE_include_directive : require

#include "shared/frame_bindings.glsl"
#include "shared/vertex_layout.h"

layout(location = kVertexPositionLocation) in vec3 in_position;
layout(location = kVertexNormalLocation) in vec3 in_normal;
layout(location = kVertexColourLocation) in vec3 in_colour;
layout(location = kVertexFacadeUvLocation) in vec2 in_facade_uv;
layout(location = kVertexBuildingLocation) in uint in_building;

layout(location = 0) out vec3 out_world_position;
layout(location = 1) out vec3 out_normal;
layout(location = 2) out vec3 out_colour;

// engine/modules/mesh_buffers.hpp's RankLift: ground layers are lifted towards the camera by
// their draw's rank (gl_InstanceIndex); zero for everything else.
layout(constant_id = 0) const float kLiftConstantPerRank = 0.0;
layout(constant_id = 1) const float kLiftSlopePerRank = 0.0;

// invariant: the same math must give the same bits in every pipeline using this shader.
invariant gl_Position;

// The depth a rasteriser's bias of rank * (constant, slope) would add, for the plane through
// this vertex across its normal. Reversed-Z with an infinite far plane: depth = near / w, whose
// reciprocal w is affine across the screen for a plane, so its change per pixel follows from
// the plane's view-space normal and its distance from the camera.
float rankLift(vec4 clip) {
  float rank = float(gl_InstanceIndex);
  if (rank == 0.0 || clip.w <= 0.0) return 0.0;
  vec3 n_view = mat3(frame.view) * in_normal;
  float plane_distance = max(abs(dot(in_normal, in_position - frame.camera_position.xyz)), 1e-3);
  float per_pixel = frame.projection.z / plane_distance *
                    max(abs(n_view.x) * 2.0 * frame.viewport.z / abs(frame.projection.x),
                        abs(n_view.y) * 2.0 * frame.viewport.w / abs(frame.projection.y));
  float depth = clip.z / clip.w;
  float resolution = exp2(floor(log2(max(depth, 1e-30))) - 23.0);
  return rank * (kLiftConstantPerRank * resolution + kLiftSlopePerRank * per_pixel);
}

void main() {
  gl_Position = frame.view_proj * vec4(in_position, 1.0);
  if (kLiftConstantPerRank != 0.0 || kLiftSlopePerRank != 0.0)
    gl_Position.z += rankLift(gl_Position) * gl_Position.w;
  out_world_position = in_position;
  out_normal = in_normal;
  out_colour = in_colour;
}
