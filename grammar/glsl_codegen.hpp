#pragma once
// GLSL 450 for every grammar of a library, to be included (textually) into the engine's
// fragment shader. No #version line; guarded by POLIS_FACADE_GRAMMARS. The interface:
//
//   struct FacadeQuery { vec2 uv; vec2 size; float levels; uint seed; uint building_class;
//                        uint shop; uint material; uint entrance_count; vec4 entrance_u;
//                        uint entrance_main_mask; };
//   struct FacadeHit { uint terminal; vec2 cell_min; vec2 cell_size; uint cell_key;
//                      float depth; vec2 local; };
//   FacadeHit evalFacade(uint grammar, FacadeQuery q);      // switch over the grammars
//   FacadeHit evalFacade_<name>(FacadeQuery q);             // one per grammar
//   const uint kFacadeTerminalCount; kTerminalMaterial[], kTerminalColour[] (linear RGB),
//   kTerminalDepth[], kTerminalAsset[], kTerminalFlags[] (terminal_info.hpp bits).
//
// uv and size are facade metres (u along the wall, v up from its base); the other fields
// mirror FacadeAttributes. Each node is a function calling its children's (the grammar is a
// DAG, so nothing recurses and each node runs at most once per pixel); a grammar whose shared
// rules would expand past 4,096 nodes is emitted as a bounded loop over a switch instead.
#include <string>

#include "grammar/library.hpp"

namespace polis::grammar {

std::string generateGlsl(const Library& library);

// A GLSL float literal that parses back to exactly `v` (9 significant digits, always
// with a '.' or exponent so GLSL reads it as float).
std::string glslFloat(float v);

}  // namespace polis::grammar
