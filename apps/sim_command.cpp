#include "apps/sim_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>

#include "apps/commands.hpp"
#include "traffic/calibration.hpp"

namespace polis {

bool SimCommand::parsed() const { return calibrate && calibrate->parsed(); }

void addSimCommand(CLI::App& app, SimCommand& cmd) {
  auto* sim = app.add_subcommand("sim", "Traffic simulation tools (SUMO)");
  sim->require_subcommand(1);
  cmd.calibrate = sim->add_subcommand(
      "calibrate", "Calibrate random demand to traffic counts (routeSampler) and report GEH per counted edge");
  cmd.calibrate->add_option("--net", cmd.net, "SUMO network (.net.xml or .net.xml.gz)")->required();
  cmd.calibrate->add_option("--counts", cmd.counts, "Counts: SUMO edgedata XML, attribute entered")->required();
  cmd.calibrate->add_option("--work-dir", cmd.work_dir, "Where the routes and outputs go")->capture_default_str();
  cmd.calibrate->add_option("--seed", cmd.seed, "Seed of the candidate routes and the sampling")->capture_default_str();
  cmd.calibrate->add_option("--hold-out", cmd.hold_out_every,
                            "Leave every N-th counted edge out of the calibration, only compare it (0: none)")
      ->capture_default_str();
  cmd.calibrate->add_option("--begin", cmd.begin_s, "Interval start (s) instead of the counts file's");
  cmd.calibrate->add_option("--end", cmd.end_s, "Interval end (s) instead of the counts file's");
}

int SimCommand::run() const {
  Diagnostics diagnostics;
  const auto counts = readEdgeCounts(this->counts, diagnostics);
  auto report = [&] {
    if (diagnostics.count()) diagnostics.print(stderr);
  };
  if (!counts) {
    report();
    return kExitUnusable;
  }
  CalibrationOptions options;
  options.seed = seed;
  options.hold_out_every = hold_out_every;
  options.begin_s = begin_s;
  options.end_s = end_s;
  const auto result = calibrateToCounts(net, *counts, options, work_dir, diagnostics);
  report();
  if (!result) return kExitUnusable;
  std::printf("%zu routes sampled; GEH on hourly flows:\n", result->vehicles);
  std::printf("%-24s %8s %9s %6s\n", "edge", "counted", "simulated", "GEH");
  for (const EdgeComparison& e : result->edges)
    std::printf("%-24s %8.0f %9.0f %6.2f%s\n", e.edge.c_str(), e.counted, e.simulated, e.geh,
                e.calibrated ? "" : "  (held out)");
  std::printf("GEH < 5 on %.0f%% of the calibrated edges", 100 * result->calibrated_share);
  if (hold_out_every) std::printf(", %.0f%% of the held-out ones", 100 * result->held_out_share);
  std::printf("\n");
  return result->calibrated_share == 1.0 ? kExitOk : kExitWarnings;
}

}  // namespace polis
