#include "traffic/sumo_tools.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

extern char** environ;

namespace polis {
namespace fs = std::filesystem;

std::optional<fs::path> sumoHome() {
  if (const char* home = std::getenv("SUMO_HOME"); home && *home && fs::exists(fs::path(home) / "data"))
    return fs::path(home);
  if (fs::exists("/usr/share/sumo/data/typemap")) return fs::path("/usr/share/sumo");
  return std::nullopt;
}

std::string sumoPython() { return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3"; }

ToolRun runTool(const std::vector<std::string>& argv, const fs::path& log_file) {
  ToolRun run;
  std::vector<std::string> args = argv;
  std::vector<char*> pointers;
  for (std::string& a : args) pointers.push_back(a.data());
  pointers.push_back(nullptr);
  // The tools read SUMO_HOME; a child environment with it set leaves ours untouched.
  std::vector<std::string> env_strings;
  for (char** e = environ; *e; ++e)
    if (std::string_view(*e).rfind("SUMO_HOME=", 0) != 0) env_strings.emplace_back(*e);
  if (const auto home = sumoHome()) env_strings.push_back("SUMO_HOME=" + home->string());
  std::vector<char*> env;
  for (std::string& e : env_strings) env.push_back(e.data());
  env.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  pid_t child = 0;
  const int spawned = posix_spawnp(&child, pointers[0], &actions, nullptr, pointers.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    run.log = argv[0] + ": cannot start (" + std::string(std::strerror(spawned)) + ")";
    return run;
  }
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  std::ifstream in(log_file);
  std::stringstream s;
  s << in.rdbuf();
  run.log = s.str();
  return run;
}

std::string logTail(const std::string& log, std::size_t lines) {
  std::size_t end = log.size();
  while (end > 0 && log[end - 1] == '\n') --end;
  std::size_t start = end;
  for (std::size_t n = 0; start > 0 && n < lines; --start)
    if (log[start - 1] == '\n' && ++n == lines) break;
  return log.substr(start, end - start);
}

}  // namespace polis
