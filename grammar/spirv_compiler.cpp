#include "grammar/spirv_compiler.hpp"
#include "support/atomic_file.hpp"
#include "support/fnv1a.hpp"

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <mutex>

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <glslang/build_info.h>

namespace polis::grammar {
namespace {

std::atomic<uint64_t> g_invocations{0};
// glslang's process-wide initialisation and its symbol tables are not safe to build from
// several threads at once in the Debian 12 version; compiles are rare, so serialise them.
std::mutex g_glslang_mutex;

std::string cacheName(std::string_view source, ShaderStage stage) {
  uint64_t h = fnv1a(glslangVersionString());
  h = fnv1a(std::to_string(static_cast<uint32_t>(stage)) + "|vulkan1.2|spv1.5|", h);
  h = fnv1a(source, h);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx.spv", static_cast<unsigned long long>(h));
  return buf;
}

bool readCache(const std::filesystem::path& file, std::vector<uint32_t>& words) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const auto bytes = static_cast<size_t>(in.tellg());
  if (bytes < 20 || bytes % 4 != 0) return false;
  words.resize(bytes / 4);
  in.seekg(0);
  in.read(reinterpret_cast<char*>(words.data()), static_cast<std::streamsize>(bytes));
  return in.good() && words[0] == 0x07230203u;  // SPIR-V magic: a torn or foreign file misses
}

void writeCache(const std::filesystem::path& dir, const std::string& name, const std::vector<uint32_t>& words) {
  // A cache that cannot be written costs the next run a compile, nothing else: no message.
  writeFileAtomically(dir / name, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(words.data()),
                                                          words.size() * sizeof(uint32_t)));
}

EShLanguage language(ShaderStage s) {
  switch (s) {
    case ShaderStage::Vertex: return EShLangVertex;
    case ShaderStage::Fragment: return EShLangFragment;
    case ShaderStage::Compute: return EShLangCompute;
  }
  return EShLangFragment;
}

SpirvResult runGlslang(std::string_view source, ShaderStage stage) {
  std::lock_guard lock(g_glslang_mutex);
  static const bool initialised = glslang::InitializeProcess();
  SpirvResult r;
  if (!initialised) {
    r.error = "glslang failed to initialise";
    return r;
  }
  ++g_invocations;
  const EShLanguage lang = language(stage);
  glslang::TShader shader(lang);
  const std::string text(source);
  const char* strings[] = {text.c_str()};
  const int lengths[] = {static_cast<int>(text.size())};
  shader.setStringsWithLengths(strings, lengths, 1);
  shader.setEnvInput(glslang::EShSourceGlsl, lang, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_2);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_5);
  const auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
  if (!shader.parse(GetDefaultResources(), 450, false, messages)) {
    r.error = std::string(shader.getInfoLog()) + shader.getInfoDebugLog();
    return r;
  }
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) {
    r.error = std::string(program.getInfoLog()) + program.getInfoDebugLog();
    return r;
  }
  spv::SpvBuildLogger logger;
  glslang::SpvOptions options;
  options.validate = false;
  glslang::GlslangToSpv(*program.getIntermediate(lang), r.words, &logger, &options);
  if (r.words.empty()) {
    r.error = "SPIR-V generation failed: " + logger.getAllMessages();
    return r;
  }
  r.ok = true;
  return r;
}

}  // namespace

std::string glslangVersionString() {
  return "glslang " + std::to_string(GLSLANG_VERSION_MAJOR) + "." + std::to_string(GLSLANG_VERSION_MINOR) + "." +
         std::to_string(GLSLANG_VERSION_PATCH) + GLSLANG_VERSION_FLAVOR;
}

uint64_t glslangInvocationCount() { return g_invocations.load(); }

std::filesystem::path defaultSpirvCacheDir() {
  if (const char* d = std::getenv("POLIS_CACHE_DIR"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::filesystem::path(x) / "polis" / "spirv";
  if (const char* h = std::getenv("HOME"); h && *h) return std::filesystem::path(h) / ".cache" / "polis" / "spirv";
  return {};
}

SpirvResult compileToSpirv(std::string_view source, ShaderStage stage, const std::filesystem::path& cache_dir) {
  try {
    const std::string name = cacheName(source, stage);
    if (!cache_dir.empty()) {
      SpirvResult hit;
      if (readCache(cache_dir / name, hit.words)) {
        hit.ok = true;
        hit.cache_hit = true;
        return hit;
      }
    }
    SpirvResult r = runGlslang(source, stage);
    if (r.ok && !cache_dir.empty()) writeCache(cache_dir, name, r.words);
    return r;
  } catch (const std::exception& e) {
    SpirvResult r;
    r.error = std::string("SPIR-V compilation failed: ") + e.what();
    return r;
  }
}

}  // namespace polis::grammar
