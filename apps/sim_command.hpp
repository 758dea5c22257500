#pragma once
// `polis sim calibrate --net NET --counts COUNTS`: the demand of a SUMO network calibrated to
// its traffic counts (traffic/calibration.hpp), with the GEH of every counted edge, those held
// out of the calibration included.
#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace polis {

struct SimCommand {
  CLI::App* calibrate = nullptr;
  std::string net, counts, work_dir = "out/calibration";
  unsigned seed = 42;
  unsigned hold_out_every = 0;
  std::optional<double> begin_s, end_s;
  bool parsed() const;
  int run() const;  // 0: every edge GEH < 5; 1: some not; 2: unusable input
};

void addSimCommand(CLI::App& app, SimCommand& cmd);

}  // namespace polis
