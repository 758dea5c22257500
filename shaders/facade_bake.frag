#version 450
// Coverage by material group of the asset's frontmost surface (shared/facade_detail.h):
// frames, wood and doors, stone, metal. Glass, wall linings and signs stay uncovered so the
// flat pass shows its own (the recess with the sky in its glass, the sign with its icon).
#extension GL_GOOGLE_include_directive : require

#include "shared/facade_detail.h"

layout(location = 0) flat in uint in_material;
layout(location = 0) out vec4 out_coverage;

void main() {
  uint m = in_material;
  out_coverage = vec4(m == kDetailMaterialFrame ? 1.0 : 0.0,
                      m == kDetailMaterialWood || m == kDetailMaterialDoor ? 1.0 : 0.0,
                      m == kDetailMaterialStone || m == kDetailMaterialConcrete ? 1.0 : 0.0,
                      m == kDetailMaterialMetal ? 1.0 : 0.0);
}
