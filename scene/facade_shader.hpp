#pragma once
// The facade colour shader of a grammar library: shaders/runtime/facade_grammar.frag with the
// library's generated GLSL and the constants it needs, compiled to SPIR-V at run time (cached
// on disk by source hash, so a second start with the same grammars skips glslang).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "grammar/library.hpp"
#include "importers/facade_assets.hpp"

namespace polis {

enum class FacadeShaderKind {
  Color,  // runtime/facade_grammar.frag: the walls' colour pass
  Proxy,  // runtime/facade_proxy.frag: detail requests from the proxy volumes
};

// The complete GLSL source (with #version): constants, generated grammars, the template.
// `assets`: the detail meshes by name (LOD distance, anchor); nullptr or a missing asset: its
// terminals are shaded flat and never ask for a mesh.
std::string composeFacadeShaderSource(const grammar::Library& library,
                                      const FacadeAssetLibrary* assets = nullptr,
                                      FacadeShaderKind kind = FacadeShaderKind::Color);

// How far the library's protruding assets (balconies, cornices) reach out of the wall, and the
// farthest of their LOD distances: the proxy volumes' size. Zero depth: nothing protrudes.
struct FacadeProxyReach {
  float depth_m = 0;
  float lod_m = 0;
};
FacadeProxyReach facadeProxyReach(const grammar::Library& library,
                                  const FacadeAssetLibrary* assets);

struct FacadeShader {
  bool ok = false;
  std::vector<uint32_t> spirv;
  std::vector<uint32_t> proxy_spirv;  // empty when nothing protrudes
  // The library's grammar per building class, for the renderer's specialized pipelines.
  std::vector<uint32_t> grammar_for_class;
  FacadeProxyReach proxy_reach;
  std::string error;  // glslang's log or a missing embedded source
  bool cache_hit = false;
  double seconds = 0;
};

FacadeShader buildFacadeShader(const grammar::Library& library,
                               const std::filesystem::path& cache_dir,
                               const FacadeAssetLibrary* assets = nullptr);

class Renderer;
class Diagnostics;

// Where the standard grammars live (found like data files: the source tree has them).
inline constexpr const char* kGrammarLibraryName = "grammar/library";
inline constexpr const char* kFacadeAssetCatalogueName = "assets/facade/catalogue.toml";

// Loads the grammar library at `paths` (files or folders; empty: kGrammarLibraryName), builds
// its shader and hands it to the renderer. Grammar errors and a failed compile are warnings
// (category "grammar") naming file:line:col; the walls then stay flat. Returns whether the
// grammar shader is in use.
bool useFacadeGrammars(Renderer& renderer, const std::vector<std::filesystem::path>& paths,
                       const std::filesystem::path& scene_dir, Diagnostics& diagnostics,
                       bool quiet);

// Resolves `#include "name"` against the embedded shader sources (the includer's folder
// first, then shaders/), each file once; a missing include is reported in `error`.
std::string flattenEmbeddedSource(const std::string& path, std::string& error);

}  // namespace polis
