// Conservative requests for facade detail that sticks out of its wall, composed and compiled at
// run time like facade_grammar.frag (the composer adds kAssetOutM and kProxyMinOutM).
//
// The wall's own pixels ask for every cell they show. What they miss is detail whose wall is
// not on screen: at the image's edge a balcony's own wall lies outside the image while the
// balcony reaches in (a ray through a balcony meets the wall in another cell). At silhouettes
// the wall behind the detail is on screen and asks itself; facade_detail.vert then keeps the
// part at its true depth. Each proxy fragment is a ray entering the slab in front of the wall
// (facade_proxy.vert, only for walls whose slab crosses the image's edge): the grammar runs at
// points along its way through the slab and asks for the protruding assets whose cells it
// crosses at their height out of the wall.
#extension GL_GOOGLE_include_directive : require

#include "shared/frame_counters.glsl"
#include "shared/lighting.glsl"
#include "shared/facade_inputs.glsl"
#include "runtime/facade_materials.glsl"
#include "runtime/facade_requests.glsl"

layout(early_fragment_tests) in;

// Along the ray's way, one point per this many metres across and up the wall: finer than the
// narrowest protruding cell (a 1.2 m balcony, a 0.45 m cornice band).
const vec2 kProxySampleSpacingM = vec2(0.9, 0.35);
const int kProxyMaxSamples = 6;

bool onScreen(vec3 world) {
  vec4 clip = frame.view_proj * vec4(world, 1.0);
  return clip.w > 0.0 && all(lessThanEqual(abs(clip.xy), vec2(clip.w)));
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

// Ray parameter where p + s d leaves the box [0, size] x [0, depth] (s >= 0).
float slabExit(vec3 p, vec3 d, vec3 box) {
  vec3 inv = 1.0 / max(abs(d), vec3(1e-6));
  vec3 to_far = mix(p, box - p, step(0.0, d));  // distance to the face the ray heads for
  vec3 s = to_far * inv;
  return max(min(s.x, min(s.y, s.z)), 0.0);
}

void main() {
  countProxyFragment();
  vec3 n = io_normal;
  vec3 t = vec3(-n.y, n.x, 0.0);
  vec3 rel = io_world_position - io_start;
  vec3 p = vec3(dot(rel, t), rel.z, dot(rel, n));
  vec3 eye = frame.camera_position.xyz - io_start;
  vec3 d = p - vec3(dot(eye, t), eye.z, dot(eye, n));
  vec3 box = vec3(io_size, kProxyDepthM);
  float s_end = slabExit(p, d, box);
  if (d.z < 0.0) s_end = min(s_end, p.z / -d.z);
  // The ray's way through the slab, seen from the front, is a short segment on the wall. Where
  // the wall under a point of it is on screen, that wall pixel asks for its cell itself (unless
  // something hides the wall there: not covered). Only points whose wall is off screen run the
  // grammar, so walls inside the image cost a fragment and no evaluation.
  vec2 across = d.xy * s_end;
  vec2 steps = abs(across) / kProxySampleSpacingM;
  int samples = int(clamp(ceil(max(steps.x, steps.y)), 0.0, float(kProxyMaxSamples)));
  uint grammar = io_ids.x == 0u ? kGrammarForClass[min(fgWall_building_class(io_ids), 9u)] : io_ids.x - 1u;
  uint last_cell = 0xFFFFFFFFu;
  for (int i = 0; i < samples; ++i) {
    vec3 q = p + d * (s_end * (float(i) + 0.5) / float(samples));
    vec2 uv = clamp(q.xy, vec2(0.0), io_size);
    if (onScreen(io_start + t * uv.x + vec3(0.0, 0.0, uv.y))) continue;
    FacadeHit hit = evalFacade(grammar, facadeQuery(uv));
    countProxyEvaluation();
    if (hit.cell_key == last_cell) continue;
    last_cell = hit.cell_key;
    uint asset = kTerminalAsset[min(hit.terminal, kFacadeTerminalCount - 1u)];
    if (asset == 0u || asset >= kAssetSlots) continue;
    if (kAssetOutM[asset] < max(q.z, kProxyMinOutM)) continue;
    requestDetail(hit);
  }
}
