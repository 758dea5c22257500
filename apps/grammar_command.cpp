#include "apps/grammar_command.hpp"

#include <cstdio>
#include <fstream>

#include <CLI/CLI.hpp>

#include "apps/commands.hpp"
#include "grammar/glsl_codegen.hpp"
#include "grammar/library.hpp"
#include "support/atomic_file.hpp"

namespace polis {
namespace {

grammar::LibraryResult load(const std::vector<std::string>& files) {
  std::vector<std::filesystem::path> paths(files.begin(), files.end());
  auto r = grammar::loadLibrary(paths);
  std::fputs(grammar::formatDiagnostics(r.diagnostics).c_str(), stderr);
  return r;
}

int runCheck(const std::vector<std::string>& files) {
  const auto r = load(files);
  size_t warnings = 0, errors = 0;
  for (const auto& d : r.diagnostics) (d.severity == grammar::Severity::Error ? errors : warnings)++;
  if (!r.ok) {
    std::fprintf(stderr, "%zu error(s), %zu warning(s)\n", errors, warnings);
    return kExitUnusable;
  }
  std::printf("%zu grammar(s), %zu terminal(s), %zu warning(s)\n", r.library.grammars.size(),
              r.library.terminals.size() - 1, warnings);
  for (uint32_t c = 0; c < grammar::kBuildingClassCount; ++c) {
    const auto bc = static_cast<grammar::BuildingClass>(c);
    std::printf("  %-12s -> %s\n", std::string(grammar::buildingClassName(bc)).c_str(),
                r.library.grammars[r.library.grammarForClass(bc)].ir.name.c_str());
  }
  return kExitOk;
}

int runGlsl(const std::vector<std::string>& files, const std::string& out) {
  const auto r = load(files);
  if (!r.ok) return kExitUnusable;
  const std::string glsl = grammar::generateGlsl(r.library);
  if (out.empty()) {
    std::fputs(glsl.c_str(), stdout);
    return kExitOk;
  }
  if (const std::string error = writeFileAtomically(out, glsl); !error.empty()) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return kExitUnusable;
  }
  return kExitOk;
}

}  // namespace

bool GrammarCommand::parsed() const { return (check && check->parsed()) || (glsl && glsl->parsed()); }

int GrammarCommand::run() const {
  if (check && check->parsed()) return runCheck(check_files);
  if (glsl && glsl->parsed()) return runGlsl(glsl_files, glsl_out);
  return kExitUnusable;
}

void addGrammarCommand(CLI::App& app, GrammarCommand& cmd) {
  auto* g = app.add_subcommand("grammar", "Facade grammars (.fgr): check them, print their GLSL");
  g->require_subcommand(1);
  cmd.check = g->add_subcommand("check", "Parse and check grammar files; exit 0 when valid (warnings allowed), 2 on errors");
  cmd.check->add_option("files", cmd.check_files, "Grammar files or directories of *.fgr")->required();
  cmd.glsl = g->add_subcommand("glsl", "Print the GLSL the engine includes for these grammars");
  cmd.glsl->add_option("files", cmd.glsl_files, "Grammar files or directories of *.fgr")->required();
  cmd.glsl->add_option("--out", cmd.glsl_out, "Write to this file instead of stdout");
}

}  // namespace polis
