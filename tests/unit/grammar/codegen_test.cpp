// GLSL generation (golden for a small grammar), glslang compilation of the whole shipped
// library inside a fragment shader, and the on-disk SPIR-V cache.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

#include "golden.hpp"
#include "grammar/glsl_codegen.hpp"
#include "grammar/spirv_compiler.hpp"

namespace polis::grammar {
namespace {

const std::filesystem::path kData = std::filesystem::path(POLIS_TEST_DATA_DIR) / "grammar";

// A fragment shader that uses every part of the interface, so nothing is optimised away
// before glslang has checked it.
std::string fragmentShader(const std::string& glsl) {
  return "#version 450\n" + glsl + R"(
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_colour;
layout(push_constant) uniform Push { vec2 size; float levels; uint seed; uint grammar; uint shop; } pc;
void main() {
  FacadeQuery q;
  q.uv = v_uv * pc.size; q.size = pc.size; q.levels = pc.levels; q.seed = pc.seed;
  q.building_class = 0u; q.shop_kind = pc.shop; q.material = 0u; q.entrance_count = 2u;
  q.entrance_u = vec4(1.0, 5.0, 0.0, 0.0); q.entrance_main_mask = 1u;
  FacadeHit h = evalFacade(pc.grammar, q);
  vec3 c = kTerminalColour[h.terminal];
  if ((kTerminalFlags[h.terminal] & kTerminalFlagLit) != 0u) c += vec3(0.1);
  o_colour = vec4(c * float(kTerminalMaterial[h.terminal] + kTerminalAsset[h.terminal]), h.depth)
           + vec4(h.local, h.cell_min + h.cell_size) * float(h.cell_key & 1u);
}
)";
}

std::filesystem::path tempDir(const char* name) {
  auto d = std::filesystem::temp_directory_path() / ("polis-" + std::string(name) + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(d);
  return d;
}

TEST(Codegen, SmallGrammarMatchesGolden) {
  const auto r = loadLibrary({kData / "glsl" / "small.fgr"});
  ASSERT_TRUE(r.ok) << formatDiagnostics(r.diagnostics);
  test::expectGolden(generateGlsl(r.library), kData / "glsl" / "small.glsl");
}

TEST(Codegen, FloatLiteralsRoundTrip) {
  for (float v : {0.0f, 1.0f, -2.5f, 0.1f, 1e-7f, 123456.789f, 3.0f / 7.0f}) {
    const std::string s = glslFloat(v);
    EXPECT_NE(s.find_first_of(".e"), std::string::npos) << s;
    EXPECT_EQ(std::strtof(s.c_str(), nullptr), v) << s;
  }
}

TEST(Codegen, ShippedLibraryCompilesWithGlslang) {
  const auto lib = loadLibrary({std::filesystem::path(POLIS_SOURCE_DIR) / "grammar" / "library"});
  ASSERT_TRUE(lib.ok) << formatDiagnostics(lib.diagnostics);
  const std::string glsl = generateGlsl(lib.library);
  EXPECT_NE(glsl.find("const uint kFacadeTerminalCount = " + std::to_string(lib.library.terminals.size()) + "u;"),
            std::string::npos);
  for (const auto& g : lib.library.grammars)
    EXPECT_NE(glsl.find("FacadeHit evalFacade_" + g.ir.name + "(FacadeQuery q)"), std::string::npos);
  const auto r = compileToSpirv(fragmentShader(glsl), ShaderStage::Fragment, {});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_FALSE(r.cache_hit);
  EXPECT_GT(r.words.size(), 1000u);
  EXPECT_EQ(r.words[0], 0x07230203u);
}

// The shipped grammars are nested branches, one function per node; a grammar whose shared
// rules would expand past the inlining limit keeps the loop over a switch, and both compile.
TEST(Codegen, TreeFormUnlessTheExpansionIsTooLarge) {
  const auto shipped = loadLibrary({std::filesystem::path(POLIS_SOURCE_DIR) / "grammar" / "library"});
  ASSERT_TRUE(shipped.ok) << formatDiagnostics(shipped.diagnostics);
  const std::string tree = generateGlsl(shipped.library);
  EXPECT_EQ(tree.find("fStep"), std::string::npos);
  EXPECT_NE(tree.find("FacadeHit fgN_residential_"), std::string::npos);

  // Every rule uses the next one twice: 2^14 nodes once expanded.
  std::string text = "grammar doubling for residential {\n  Facade -> split(x) { ~1: R1 | ~1: R1 }\n";
  for (int i = 1; i < 13; ++i) {
    const std::string next = "R" + std::to_string(i + 1);
    text += "  R" + std::to_string(i) + " -> split(" + (i % 2 ? "y" : "x") + ") { ~1: " + next + " | ~1: " + next + " }\n";
  }
  text += "  R13 -> Wall\n  terminal Wall { material wall; }\n}\n";
  const auto dir = tempDir("codegen-doubling");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "doubling.fgr") << text;
  const auto doubling = loadLibrary({dir / "doubling.fgr"});
  ASSERT_TRUE(doubling.ok) << formatDiagnostics(doubling.diagnostics);
  const std::string loop = generateGlsl(doubling.library);
  EXPECT_NE(loop.find("fStep"), std::string::npos);
  EXPECT_EQ(loop.find("fgN_doubling_"), std::string::npos);
  const auto r = compileToSpirv(fragmentShader(loop), ShaderStage::Fragment, {});
  EXPECT_TRUE(r.ok) << r.error;
  std::filesystem::remove_all(dir);
}

TEST(Codegen, IncludedTwiceIsHarmless) {
  const auto lib = loadLibrary({kData / "glsl" / "small.fgr"});
  const std::string glsl = generateGlsl(lib.library);
  const auto r = compileToSpirv(fragmentShader(glsl + glsl), ShaderStage::Fragment, {});
  EXPECT_TRUE(r.ok) << r.error;
}

TEST(SpirvCache, SecondCompileIsACacheHitWithoutGlslang) {
  const auto dir = tempDir("spirv-cache");
  const std::string src = "#version 450\nlayout(location = 0) out vec4 o;\nvoid main() { o = vec4(0.25); }\n";
  const uint64_t before = glslangInvocationCount();
  const auto first = compileToSpirv(src, ShaderStage::Fragment, dir);
  ASSERT_TRUE(first.ok) << first.error;
  EXPECT_FALSE(first.cache_hit);
  EXPECT_EQ(glslangInvocationCount(), before + 1);
  const auto second = compileToSpirv(src, ShaderStage::Fragment, dir);
  ASSERT_TRUE(second.ok);
  EXPECT_TRUE(second.cache_hit);
  EXPECT_EQ(glslangInvocationCount(), before + 1);
  EXPECT_EQ(second.words, first.words);
  // Another stage or source is another entry.
  const auto other = compileToSpirv(src + "// changed\n", ShaderStage::Fragment, dir);
  EXPECT_FALSE(other.cache_hit);
  EXPECT_EQ(glslangInvocationCount(), before + 2);
  // A corrupt entry is recompiled, not trusted.
  for (const auto& e : std::filesystem::directory_iterator(dir)) std::ofstream(e.path(), std::ios::binary) << "junk";
  const auto again = compileToSpirv(src, ShaderStage::Fragment, dir);
  EXPECT_TRUE(again.ok);
  EXPECT_FALSE(again.cache_hit);
  std::filesystem::remove_all(dir);
}

TEST(SpirvCache, ErrorsCarryTheGlslangLog) {
  const auto r = compileToSpirv("#version 450\nvoid main() { undefined_thing = 1; }\n", ShaderStage::Fragment, {});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("undefined_thing"), std::string::npos) << r.error;
  EXPECT_TRUE(r.words.empty());
}

TEST(SpirvCache, DefaultDirFollowsTheEnvironment) {
  setenv("POLIS_CACHE_DIR", "/tmp/polis-a", 1);
  EXPECT_EQ(defaultSpirvCacheDir(), std::filesystem::path("/tmp/polis-a"));
  unsetenv("POLIS_CACHE_DIR");
  setenv("XDG_CACHE_HOME", "/tmp/xdg", 1);
  EXPECT_EQ(defaultSpirvCacheDir(), std::filesystem::path("/tmp/xdg/polis/spirv"));
  unsetenv("XDG_CACHE_HOME");
  setenv("HOME", "/home/someone", 1);
  EXPECT_EQ(defaultSpirvCacheDir(), std::filesystem::path("/home/someone/.cache/polis/spirv"));
}

}  // namespace
}  // namespace polis::grammar
