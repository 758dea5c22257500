// Grammar facades, composed and compiled at run time (scene/facade_shader): the composer puts
// the #version line, the material and flag constants of grammar/terminal_info.hpp, the shop
// sign colours and the generated grammar code (evalFacade) before this file.
//
// Runs after the depth prepass with depth EQUAL, so the grammar is evaluated exactly once per
// visible wall pixel and never for hidden ones. Recessed terminals (windows, doors) are shown with real
// depth by intersecting the view ray with the recess box of their cell: the back plane, or the
// reveal the ray meets first, lit with that face's normal and shadowed by the recess edge.
#extension GL_GOOGLE_include_directive : require

#include "shared/frame_counters.glsl"
#include "shared/lighting.glsl"
#include "shared/facade_inputs.glsl"
#include "runtime/facade_materials.glsl"
#include "runtime/facade_requests.glsl"

layout(early_fragment_tests) in;

// The grammar of every wall this pipeline draws (engine/modules/facade_module.hpp's
// kFacadeGrammarConstantId); unset, each wall picks its own. Specialized, the other grammars'
// code is gone from the pipeline.
layout(constant_id = 0) const uint kSpecializedGrammar = 0xFFFFFFFFu;

layout(location = 0) out vec4 out_colour;

// The linear value an sRGB target stores back as exactly `byte`.
float srgbByteToLinear(uint byte) {
  float c = float(min(byte, 255u)) / 255.0;
  return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}

FacadeQuery facadeQuery(vec2 uv) {
  FacadeQuery q;
  q.uv = uv;
  q.size = io_size;
  q.levels = io_colour.w;
  q.seed = io_ids.y;
  fgUnpackWallAttributes(q, io_ids);  // the table's attributes (wall_attribute_table.hpp)
  q.entrance_count = io_ids.w & 0xFu;
  q.entrance_u = io_entrances;
  q.entrance_main_mask = (io_ids.w >> 4) & 0xFu;
  return q;
}

void main() {
  countShadedFragment();
  g_footprint_m = max(length(dFdx(io_facade_uv)), length(dFdy(io_facade_uv)));
  vec3 n = io_normal;
  vec3 t = vec3(-n.y, n.x, 0.0);  // along the wall, u grows this way
  vec3 to_eye = frame.camera_position.xyz - io_world_position;
  // View direction in facade space: x along u, y up v, z out of the wall (towards the eye).
  vec3 eye_f = vec3(dot(to_eye, t), to_eye.z, dot(to_eye, n));
  vec3 sun_f = vec3(dot(frame.sun_direction.xyz, t), frame.sun_direction.z,
                    dot(frame.sun_direction.xyz, n));

  // Frames naming no grammar (0) get the one the library picks for their building class.
  uint grammar = io_ids.x == 0u ? kGrammarForClass[min(fgWall_building_class(io_ids), 9u)] : io_ids.x - 1u;
  if (kSpecializedGrammar != 0xFFFFFFFFu) grammar = kSpecializedGrammar;
  FacadeQuery q = facadeQuery(io_facade_uv);
  FacadeHit hit = evalFacade(grammar, q);
  countFacadeEvaluation();
  if ((frame.flags.x & kFrameFlagFacadeTerminals) != 0u) {
    out_colour = vec4(srgbByteToLinear(hit.terminal & 0xFFu), srgbByteToLinear(hit.terminal >> 8),
                      0.0, 1.0);
    return;
  }
  requestDetailOncePerQuad(hit);
  SurfacePoint s = facadeSurface(hit, io_facade_uv, eye_f, sun_f);
  FacadeHit front = hit;  // the cell the wall point is in: its asset, if any
  if (s.back_plane) {
    // The back-plane point lies inside the same leaf cell (facadeSurface checks), and every
    // point of a leaf's rectangle takes the same path through the splits: the grammar would
    // answer the same terminal there, so only the cell-local coordinates move.
    hit.local = clamp((s.uv - hit.cell_min) / max(hit.cell_size, vec2(1e-6)), 0.0, 1.0);
  }
  vec3 world_normal = s.normal_f.x * t + s.normal_f.y * vec3(0, 0, 1) + s.normal_f.z * n;
  // Local lights see the terminal's surface.
  uint light_surface = s.reveal ? kMaterialWall : kTerminalMaterial[min(hit.terminal, kFacadeTerminalCount - 1u)];
  setFacadeSurface(light_surface);
  LitSurface surface = facadeTerminalSurface(hit, s, world_normal, io_world_position, to_eye);
  withBakedDetail(surface, front, io_facade_uv, n);
  out_colour = vec4(tonemap(shadeSurface(surface)), 1.0);
}
