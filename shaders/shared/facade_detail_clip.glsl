// The detail fragment shaders' shared test: a recessed part is seen only through its cell.
#ifndef POLIS_FACADE_DETAIL_CLIP_GLSL
#define POLIS_FACADE_DETAIL_CLIP_GLSL

bool outsideOpening(vec2 opening, float out_m) {
  const float kSlack = 0.002;  // cell units: no cracks along the opening's edge
  return out_m < -1e-3 && (any(lessThan(opening, vec2(-kSlack))) ||
                           any(greaterThan(opening, vec2(1.0 + kSlack))));
}

#endif
