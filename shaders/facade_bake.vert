#version 450
// The far LOD bake (engine/modules/facade_textures): an asset seen from the front in asset
// space, x across and y up the cell (row 0 of the layer is y = 1), depth growing with the
// distance out of the wall so the depth test keeps the part furthest out.
layout(location = 0) in vec3 in_position;
layout(location = 1) in uint in_material;

layout(location = 0) flat out uint out_material;

void main() {
  float depth = clamp((in_position.z + 1.0) / 2.5, 0.0, 1.0);
  gl_Position = vec4(in_position.x * 2.0 - 1.0, 1.0 - in_position.y * 2.0, depth, 1.0);
  out_material = in_material;
}
