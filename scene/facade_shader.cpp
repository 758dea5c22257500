#include "scene/facade_shader.hpp"
#include "scene/city_inputs.hpp"

#include <chrono>
#include <cstdio>
#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "scene/data_paths.hpp"
#include "city/shop_icon_atlas.hpp"
#include "engine/modules/facade_module.hpp"
#include "engine/renderer.hpp"
#include "grammar/compile_diagnostics.hpp"
#include "grammar/glsl_codegen.hpp"
#include "grammar/spirv_compiler.hpp"
#include "importers/diagnostics.hpp"
#include "grammar/shop_kinds.hpp"
#include "shaders/embedded_shaders.hpp"

namespace polis {
namespace {

constexpr const char* kTemplate = "runtime/facade_grammar.frag";
constexpr const char* kProxyTemplate = "runtime/facade_proxy.frag";
// Assets reaching less than this out of the wall (sills, frames) are left to the wall's own
// pixels: a ray cannot see them without seeing the wall around them.
constexpr float kProxyMinOutM = 0.15f;

std::string folderOf(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

void flattenInto(const std::string& path, std::set<std::string>& seen, std::ostringstream& out,
                 std::string& error) {
  if (!seen.insert(path).second) return;
  const std::string_view text = findEmbeddedSource(path);
  if (text.empty()) {
    error += "no embedded shader source " + path + "\n";
    return;
  }
  std::istringstream lines{std::string(text)};
  std::string line;
  while (std::getline(lines, line)) {
    const auto hash = line.find_first_not_of(" \t");
    if (hash != std::string::npos && line.compare(hash, 8, "#include") == 0) {
      const auto open = line.find('"'), close = line.rfind('"');
      if (open != std::string::npos && close > open) {
        const std::string name = line.substr(open + 1, close - open - 1);
        const std::string local = folderOf(path) + name;
        flattenInto(findEmbeddedSource(local).empty() ? name : local, seen, out, error);
        continue;
      }
    }
    // The extension only matters to glslang's own includer, which is not used here.
    if (line.find("GL_GOOGLE_include_directive") != std::string::npos) continue;
    out << line << '\n';
  }
}

std::string linearGlsl(uint32_t srgb) {
  auto channel = [](uint32_t byte) {
    const double c = byte / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  };
  std::ostringstream s;
  s << "vec3(" << grammar::glslFloat(float(channel((srgb >> 16) & 0xFF))) << ", "
    << grammar::glslFloat(float(channel((srgb >> 8) & 0xFF))) << ", "
    << grammar::glslFloat(float(channel(srgb & 0xFF))) << ")";
  return s.str();
}

// Names the template uses for grammar/ enums, taken from their C++ values so that the two can
// never drift apart.
std::string constants() {
  using grammar::Material;
  using grammar::WallMaterial;
  std::ostringstream s;
  auto u = [&](const char* name, uint32_t value) {
    s << "const uint " << name << " = " << value << "u;\n";
  };
  const std::pair<const char*, Material> materials[] = {
      {"kMaterialWall", Material::Wall},         {"kMaterialPlaster", Material::Plaster},
      {"kMaterialBrick", Material::Brick},       {"kMaterialStone", Material::Stone},
      {"kMaterialConcrete", Material::Concrete}, {"kMaterialGlass", Material::Glass},
      {"kMaterialFrame", Material::Frame},       {"kMaterialWood", Material::Wood},
      {"kMaterialMetal", Material::Metal},       {"kMaterialDoor", Material::Door},
      {"kMaterialSign", Material::Sign},         {"kMaterialAwning", Material::Awning},
      {"kMaterialRoof", Material::Roof}};
  for (const auto& [name, m] : materials) u(name, static_cast<uint32_t>(m));
  const std::pair<const char*, WallMaterial> walls[] = {
      {"kWallMaterialPlaster", WallMaterial::Plaster}, {"kWallMaterialBrick", WallMaterial::Brick},
      {"kWallMaterialStone", WallMaterial::Stone},     {"kWallMaterialConcrete", WallMaterial::Concrete},
      {"kWallMaterialGlass", WallMaterial::Glass},     {"kWallMaterialWood", WallMaterial::Wood},
      {"kWallMaterialMetal", WallMaterial::Metal}};
  for (const auto& [name, m] : walls) u(name, static_cast<uint32_t>(m));
  // kTerminalFlag* come with the generated grammar code.
  const auto shops = grammar::shopKinds();
  u("kShopKindCount", static_cast<uint32_t>(shops.size()));
  u("kShopIconColumns", kShopIconAtlasColumns);
  u("kShopIconRows", kShopIconAtlasRows);
  s << "const uint kShopIcon[" << shops.size() << "] = uint[](";
  for (std::size_t i = 0; i < shops.size(); ++i)
    s << (i ? ", " : "") << static_cast<uint32_t>(shops[i].icon) << "u";
  s << ");\n";
  s << "const vec3 kShopSignColour[" << shops.size() << "] = vec3[](";
  for (std::size_t i = 0; i < shops.size(); ++i)
    s << (i ? ", " : "") << linearGlsl(shops[i].sign_srgb);
  s << ");\n";
  return s.str();
}

}  // namespace

FacadeProxyReach facadeProxyReach(const grammar::Library& library,
                                  const FacadeAssetLibrary* assets) {
  FacadeProxyReach reach;
  for (const std::string& name : library.assets) {
    const FacadeAsset* a = assets ? assets->find(name) : nullptr;
    if (!a || a->mesh.bounds_max.z < kProxyMinOutM) continue;
    reach.depth_m = std::max(reach.depth_m, a->mesh.bounds_max.z);
    reach.lod_m = std::max(reach.lod_m, a->entry.lod_distance_m);
  }
  return reach;
}

namespace {

// Per asset id (0: none): LOD distance (0: absent), anchor, nominal height and how far the
// mesh reaches out of the wall; the proxy volumes' depth.
std::string assetTables(const grammar::Library& library, const FacadeAssetLibrary* assets) {
  const std::size_t slots = library.assets.size() + 1;
  std::ostringstream lod, anchor, nominal, out;
  for (std::size_t id = 0; id < slots; ++id) {
    const FacadeAsset* a = id > 0 && assets ? assets->find(library.assets[id - 1]) : nullptr;
    const char* sep = id ? ", " : "";
    lod << sep << grammar::glslFloat(a ? a->entry.lod_distance_m : 0.0f);
    anchor << sep << (a ? static_cast<uint32_t>(a->entry.anchor) : 0u) << "u";
    nominal << sep << grammar::glslFloat(a ? a->entry.nominal_size_m.y : 1.0f);
    out << sep << grammar::glslFloat(a ? std::max(a->mesh.bounds_max.z, 0.0f) : 0.0f);
  }
  const FacadeProxyReach reach = facadeProxyReach(library, assets);
  std::ostringstream s;
  s << "const uint kAssetSlots = " << slots << "u;\n"
    << "const float kAssetLodM[" << slots << "] = float[](" << lod.str() << ");\n"
    << "const uint kAssetAnchor[" << slots << "] = uint[](" << anchor.str() << ");\n"
    << "const float kAssetNominalH[" << slots << "] = float[](" << nominal.str() << ");\n"
    << "const float kAssetOutM[" << slots << "] = float[](" << out.str() << ");\n"
    << "const float kProxyDepthM = " << grammar::glslFloat(std::max(reach.depth_m, 0.01f)) << ";\n"
    << "const float kProxyMinOutM = " << grammar::glslFloat(kProxyMinOutM) << ";\n";
  return s.str();
}

// Class -> grammar, from the library: walls whose frame names no grammar use this.
std::string grammarForClassTable(const grammar::Library& library) {
  std::ostringstream s;
  s << "const uint kGrammarForClass[" << grammar::kBuildingClassCount << "] = uint[](";
  for (uint32_t c = 0; c < grammar::kBuildingClassCount; ++c)
    s << (c ? ", " : "") << library.grammarForClass(static_cast<grammar::BuildingClass>(c)) << "u";
  s << ");\n";
  return s.str();
}

// Grammar files or folders: as given, beside the scene, in the repository the scene lives in,
// then in the source tree this binary was built from.
DataLookup findGrammarPath(const std::filesystem::path& name, const std::filesystem::path& scene_dir) {
  DataLookup lookup;
  auto tryPath = [&](const std::filesystem::path& p) {
    lookup.tried.push_back(p);
    std::error_code ec;
    if (!lookup.found && std::filesystem::exists(p, ec)) lookup.found = p;
  };
  tryPath(name);
  if (!name.is_absolute()) {
    if (!scene_dir.empty()) {
      tryPath(scene_dir / name);
      tryPath(scene_dir / ".." / name);
    }
#ifdef POLIS_SOURCE_DIR
    tryPath(std::filesystem::path(POLIS_SOURCE_DIR) / name);
#endif
  }
  return lookup;
}

}  // namespace

std::string flattenEmbeddedSource(const std::string& path, std::string& error) {
  std::set<std::string> seen;
  std::ostringstream out;
  flattenInto(path, seen, out, error);
  return out.str();
}

std::string composeFacadeShaderSource(const grammar::Library& library,
                                      const FacadeAssetLibrary* assets, FacadeShaderKind kind) {
  std::string error;
  std::string body =
      flattenEmbeddedSource(kind == FacadeShaderKind::Proxy ? kProxyTemplate : kTemplate, error);
  std::ostringstream s;
  s << "#version 450\n"
    << constants() << grammarForClassTable(library) << grammar::generateGlsl(library)
    << assetTables(library, assets) << body;
  return s.str();
}

FacadeShader buildFacadeShader(const grammar::Library& library,
                               const std::filesystem::path& cache_dir,
                               const FacadeAssetLibrary* assets) {
  const auto start = std::chrono::steady_clock::now();
  FacadeShader shader;
  std::string error;
  flattenEmbeddedSource(kTemplate, error);
  flattenEmbeddedSource(kProxyTemplate, error);
  if (!error.empty()) {
    shader.error = error;
    return shader;
  }
  const grammar::SpirvResult spirv = grammar::compileToSpirv(
      composeFacadeShaderSource(library, assets), grammar::ShaderStage::Fragment, cache_dir);
  shader.ok = spirv.ok;
  shader.spirv = spirv.words;
  shader.error = spirv.error;
  shader.cache_hit = spirv.cache_hit;
  shader.proxy_reach = facadeProxyReach(library, assets);
  for (uint32_t c = 0; c < grammar::kBuildingClassCount; ++c)
    shader.grammar_for_class.push_back(library.grammarForClass(static_cast<grammar::BuildingClass>(c)));
  if (spirv.ok && shader.proxy_reach.depth_m > 0) {
    const grammar::SpirvResult proxy = grammar::compileToSpirv(
        composeFacadeShaderSource(library, assets, FacadeShaderKind::Proxy),
        grammar::ShaderStage::Fragment, cache_dir);
    shader.ok = proxy.ok;
    shader.proxy_spirv = proxy.words;
    shader.error = proxy.error;
    shader.cache_hit = shader.cache_hit && proxy.cache_hit;
  }
  shader.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return shader;
}

bool useFacadeGrammars(Renderer& renderer, const std::vector<std::filesystem::path>& paths,
                       const std::filesystem::path& scene_dir, Diagnostics& diagnostics,
                       bool quiet) {
  // Flat walls change the whole look, so the reason is said at once, not only counted.
  auto fail = [&](const std::string& where, const std::string& message) {
    diagnostics.warn("grammar", where, message);
    if (!quiet) std::fprintf(stderr, "facades: %s: %s\n", where.c_str(), message.c_str());
    return false;
  };
  std::vector<std::filesystem::path> resolved;
  for (const auto& p : paths.empty() ? std::vector<std::filesystem::path>{kGrammarLibraryName} : paths) {
    const DataLookup lookup = findGrammarPath(p, scene_dir);
    if (!lookup.found) {
      return fail(p.string(), "facade grammars not found; walls drawn flat");
    }
    resolved.push_back(*lookup.found);
  }
  const grammar::LibraryResult result = grammar::loadLibrary(resolved);
  for (const grammar::Diagnostic& d : result.diagnostics)
    if (d.severity == grammar::Severity::Error) diagnostics.warn("grammar", "", formatDiagnostic(d));
  if (!result.ok || result.library.grammars.empty()) {
    return fail(resolved.front().string(), "facade grammar library unusable; walls drawn flat");
  }
  // Detail meshes beside the grammars (assets/facade/); without them terminals stay flat.
  FacadeAssetLibrary assets;
  const DataLookup catalogue =
      findGrammarPath(resolved.front() / ".." / ".." / kFacadeAssetCatalogueName, {});
  if (catalogue.found) assets = loadFacadeAssets(*catalogue.found, diagnostics);
  const FacadeShader shader =
      buildFacadeShader(result.library, grammar::defaultSpirvCacheDir(), &assets);
  if (!shader.ok) {
    return fail(resolved.front().string(),
                "facade shader failed to compile; walls drawn flat: " + shader.error);
  }
  if (!quiet)
    std::fprintf(stderr, "facades: %zu grammars, %zu terminals; shader %s in %.2f s\n",
                 result.library.grammars.size(), result.library.terminals.size(),
                 shader.cache_hit ? "from cache" : "compiled", shader.seconds);
  renderer.module<FacadeModule>().setColorShader(shader.spirv, shader.grammar_for_class);
  renderer.module<FacadeModule>().setSignAtlas(shopSignAtlas());
  renderer.module<FacadeModule>().setProxyShader(shader.proxy_spirv, shader.proxy_reach.depth_m,
                                shader.proxy_reach.lod_m);
  std::vector<DetailMesh> details;
  details.reserve(result.library.assets.size());
  for (const std::string& name : result.library.assets) {
    const FacadeAsset* a = assets.find(name);
    details.push_back(a ? detailMesh(a->mesh) : DetailMesh{});
  }
  std::vector<const DetailMesh*> meshes;
  for (const DetailMesh& d : details) meshes.push_back(d.indices.empty() ? nullptr : &d);
  renderer.module<FacadeModule>().setDetailAssets(meshes);
  return true;
}

}  // namespace polis
