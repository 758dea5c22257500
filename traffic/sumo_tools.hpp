#pragma once
// Running SUMO's command-line tools (netconvert, randomTrips.py) as child processes, with
// SUMO_HOME set so they find their type maps and schemas.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace polis {

// $SUMO_HOME, else Debian's /usr/share/sumo when it holds SUMO's data; nullopt: not installed.
std::optional<std::filesystem::path> sumoHome();

struct ToolRun {
  int exit_code = -1;  // -1: could not start
  std::string log;     // the tool's stdout and stderr
};

// The Python that runs SUMO's tools: Debian's /usr/bin/python3 when present (its numpy is the
// one sumo-tools' routeSampler needs), else python3 from PATH.
std::string sumoPython();

// Runs argv[0] (looked up in PATH) with the arguments; waits for it.
ToolRun runTool(const std::vector<std::string>& argv, const std::filesystem::path& log_file);

// The last lines of a tool's log, for a message.
std::string logTail(const std::string& log, std::size_t lines = 6);

}  // namespace polis
