#pragma once
// `polis grammar check FILE...` and `polis grammar glsl FILE...`: the facade grammar
// compiler on the command line. FILE may be a directory (all its *.fgr files).
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace polis {

struct GrammarCommand {
  CLI::App* check = nullptr;
  CLI::App* glsl = nullptr;
  std::vector<std::string> check_files;
  std::vector<std::string> glsl_files;
  std::string glsl_out;  // empty: stdout
  bool parsed() const;
  // Exit code: 0 valid (warnings allowed), 2 errors.
  int run() const;
};

// Registers `grammar` with its two subcommands on `app`; `cmd` must outlive parsing.
void addGrammarCommand(CLI::App& app, GrammarCommand& cmd);

}  // namespace polis
