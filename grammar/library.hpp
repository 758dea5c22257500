#pragma once
// Loading facade grammar libraries (.fgr files) and answering which grammar serves a class.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/compile_diagnostics.hpp"
#include "grammar/facade_attributes.hpp"
#include "grammar/ir.hpp"
#include "grammar/terminal_info.hpp"

namespace polis::grammar {

struct CompileOptions {
  // Detail meshes a terminal may name with `asset NAME;`. TerminalInfo::asset is 1 + index.
  std::vector<std::string> assets = defaultAssets();
  static std::vector<std::string> defaultAssets();
};

struct Grammar {
  GrammarIr ir;
  std::vector<BuildingClass> classes;  // from the `for` list
  bool is_default = false;             // `for ..., default`
};

struct Library {
  std::vector<Grammar> grammars;        // id = index, in file and declaration order
  std::vector<TerminalInfo> terminals;  // id = index; [0] is "none"
  std::vector<std::string> assets;      // TerminalInfo::asset - 1 indexes this
  // First grammar listing `c`, else the default grammar (the one marked `default`, else
  // grammar 0). Precondition: !grammars.empty().
  uint32_t grammarForClass(BuildingClass c) const;
  std::optional<uint32_t> grammarIdByName(std::string_view name) const;
};

struct SourceFile {
  std::string name;  // shown in diagnostics
  std::string text;
};

// ok == no error diagnostics (warnings allowed). On failure `library` holds what compiled
// cleanly is not guaranteed; callers keep their previous library.
struct LibraryResult {
  bool ok = false;
  Library library;
  std::vector<Diagnostic> diagnostics;
};

// Never throws; every problem is a diagnostic.
LibraryResult compileSources(const std::vector<SourceFile>& sources, const CompileOptions& options = {});
// Directories are expanded to their *.fgr files in name order. Safe to call again at run time
// (hot reload): it shares no state with earlier calls.
LibraryResult loadLibrary(const std::vector<std::filesystem::path>& paths, const CompileOptions& options = {});
std::vector<std::filesystem::path> expandGrammarPaths(const std::vector<std::filesystem::path>& paths);

// Polls modification times; changed() is true once per change of any file (added, removed,
// edited) since the previous call or construction.
class LibraryWatcher {
 public:
  explicit LibraryWatcher(std::vector<std::filesystem::path> paths);
  bool changed();

 private:
  std::vector<std::pair<std::filesystem::path, std::filesystem::file_time_type>> snapshot() const;
  std::vector<std::filesystem::path> m_paths;
  std::vector<std::pair<std::filesystem::path, std::filesystem::file_time_type>> m_last;
};

}  // namespace polis::grammar
