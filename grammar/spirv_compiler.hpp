#pragma once
// Run-time GLSL -> SPIR-V (Vulkan 1.2, SPIR-V 1.5) with glslang, for facade grammars and hot
// reload. Results are cached on disk by a hash of (source, stage, glslang version): a cache
// hit does not call glslang. Thread-safe; never throws.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace polis::grammar {

enum class ShaderStage : uint32_t { Vertex, Fragment, Compute };

struct SpirvResult {
  bool ok = false;
  std::vector<uint32_t> words;  // SPIR-V module when ok
  std::string error;            // glslang info log (with line numbers) when !ok
  bool cache_hit = false;       // words came from cache_dir; glslang was not run
};

// `source` is a complete shader (with #version). An empty cache_dir disables the cache; an
// unwritable one only costs the cache (the result is still returned).
SpirvResult compileToSpirv(std::string_view source, ShaderStage stage, const std::filesystem::path& cache_dir);

// $POLIS_CACHE_DIR, else $XDG_CACHE_HOME/polis/spirv, else $HOME/.cache/polis/spirv
// (empty when none of them is set).
std::filesystem::path defaultSpirvCacheDir();

// How many times this process has run glslang (for cache tests and diagnostics).
uint64_t glslangInvocationCount();

// "glslang 12.0.0", part of the cache key.
std::string glslangVersionString();

}  // namespace polis::grammar
