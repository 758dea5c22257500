#include "grammar/library.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "grammar/compiler.hpp"

namespace polis::grammar {

std::vector<std::string> CompileOptions::defaultAssets() {
  return {"window", "window_arched", "door", "door_main", "balcony",
          "cornice", "sill", "shop_window", "sign", "pilaster"};
}

uint32_t Library::grammarForClass(BuildingClass c) const {
  for (uint32_t i = 0; i < grammars.size(); ++i)
    if (std::find(grammars[i].classes.begin(), grammars[i].classes.end(), c) != grammars[i].classes.end())
      return i;
  for (uint32_t i = 0; i < grammars.size(); ++i)
    if (grammars[i].is_default) return i;
  return 0;
}

std::optional<uint32_t> Library::grammarIdByName(std::string_view name) const {
  for (uint32_t i = 0; i < grammars.size(); ++i)
    if (grammars[i].ir.name == name) return i;
  return std::nullopt;
}

namespace {

TerminalInfo noneTerminal() {
  TerminalInfo t;
  t.name = "none";
  t.material = Material::Wall;
  t.colour_source = ColourSource::Wall;
  t.colour_linear = glm::vec3(1.0f);
  t.flags = kTerminalFlagColourWall;
  return t;
}

void compileOne(const SourceFile& src, const CompileOptions& options, Library& lib, std::vector<Diagnostic>& out) {
  DiagnosticSink sink(src.name, out);
  const size_t first = out.size();
  ast::File file = parseGrammarFile(src.text, sink);
  // Lexer messages come before the parser's; present both in source order.
  std::stable_sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return a.loc.line != b.loc.line ? a.loc.line < b.loc.line : a.loc.column < b.loc.column;
  });
  if (file.grammars.empty() && sink.errorCount() == 0) sink.warning({}, "no grammar in file");
  lowerFile(file, sink, options, lib);
}

}  // namespace

LibraryResult compileSources(const std::vector<SourceFile>& sources, const CompileOptions& options) {
  LibraryResult r;
  try {
    r.library.assets = options.assets;
    r.library.terminals.push_back(noneTerminal());
    for (const auto& src : sources) compileOne(src, options, r.library, r.diagnostics);
    // A class served twice is legal (first wins) but almost always an accident.
    for (uint32_t c = 0; c < kBuildingClassCount; ++c) {
      const auto bc = static_cast<BuildingClass>(c);
      const Grammar* first = nullptr;
      for (const auto& g : r.library.grammars) {
        if (std::find(g.classes.begin(), g.classes.end(), bc) == g.classes.end()) continue;
        if (!first) first = &g;
        else r.diagnostics.push_back({Severity::Warning, g.ir.file, {},
                                      "grammar '" + g.ir.name + "' also lists class " + std::string(buildingClassName(bc)) +
                                          ", which grammar '" + first->ir.name + "' already serves"});
      }
    }
    if (r.library.grammars.empty() && !hasErrors(r.diagnostics))
      r.diagnostics.push_back({Severity::Error, sources.empty() ? "<library>" : sources.back().name, {}, "library has no grammar"});
  } catch (const std::exception& e) {
    r.diagnostics.push_back({Severity::Error, "<library>", {}, std::string("internal error: ") + e.what()});
  }
  r.ok = !hasErrors(r.diagnostics);
  return r;
}

std::vector<std::filesystem::path> expandGrammarPaths(const std::vector<std::filesystem::path>& paths) {
  std::vector<std::filesystem::path> out;
  for (const auto& p : paths) {
    std::error_code ec;
    if (std::filesystem::is_directory(p, ec)) {
      std::vector<std::filesystem::path> files;
      for (const auto& e : std::filesystem::directory_iterator(p, ec))
        if (e.path().extension() == ".fgr") files.push_back(e.path());
      std::sort(files.begin(), files.end());
      out.insert(out.end(), files.begin(), files.end());
    } else {
      out.push_back(p);
    }
  }
  return out;
}

LibraryResult loadLibrary(const std::vector<std::filesystem::path>& paths, const CompileOptions& options) {
  std::vector<SourceFile> sources;
  std::vector<Diagnostic> read_errors;
  for (const auto& p : expandGrammarPaths(paths)) {
    std::ifstream in(p, std::ios::binary);
    if (!in) {
      read_errors.push_back({Severity::Error, p.string(), {}, "cannot read file"});
      continue;
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    sources.push_back({p.string(), ss.str()});
  }
  LibraryResult r = compileSources(sources, options);
  if (!read_errors.empty()) {
    r.diagnostics.insert(r.diagnostics.begin(), read_errors.begin(), read_errors.end());
    r.ok = false;
  }
  return r;
}

LibraryWatcher::LibraryWatcher(std::vector<std::filesystem::path> paths) : m_paths(std::move(paths)) {
  m_last = snapshot();
}

std::vector<std::pair<std::filesystem::path, std::filesystem::file_time_type>> LibraryWatcher::snapshot() const {
  std::vector<std::pair<std::filesystem::path, std::filesystem::file_time_type>> s;
  for (const auto& p : expandGrammarPaths(m_paths)) {
    std::error_code ec;
    const auto t = std::filesystem::last_write_time(p, ec);
    s.emplace_back(p, ec ? std::filesystem::file_time_type::min() : t);
  }
  return s;
}

bool LibraryWatcher::changed() {
  auto now = snapshot();
  if (now == m_last) return false;
  m_last = std::move(now);
  return true;
}

}  // namespace polis::grammar
