#pragma once
// SPIR-V compiled from shaders/*.{vert,frag,comp} at build time, linked into polis_shaders.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace polis {

struct ShaderBinary {
  const uint32_t* code = nullptr;  // nullptr: no such shader
  size_t size_bytes = 0;
};

// file_name is the source's file name, e.g. "mesh.vert". Static storage, never freed.
ShaderBinary findEmbeddedShader(std::string_view file_name);
std::vector<std::string_view> embeddedShaderNames();

// GLSL text of shaders/shared/* and shaders/runtime/* for shaders composed at run time, by
// path relative to shaders/ (e.g. "shared/lighting.glsl"); empty when there is none.
std::string_view findEmbeddedSource(std::string_view path);

}  // namespace polis
