#pragma once
// Demand calibrated to traffic counts: candidate routes by randomTrips.py (validated, so every
// one is drivable), chosen by sumo-tools' routeSampler.py to match the counts of the edges
// given for calibration, then simulated (sumo, with an edgeData output over the counting
// interval) and compared edge by edge with the GEH statistic on hourly flows, the traffic
// engineers' test (GEH < 5 is a good match). Edges held out of the calibration are compared
// too, so the figure is not fitted by construction.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "importers/diagnostics.hpp"

namespace polis {

struct EdgeCount {
  std::string edge;  // SUMO edge id
  double count = 0;  // vehicles entering the edge over the interval
};

struct EdgeCounts {
  double begin_s = 0, end_s = 3600;
  std::vector<EdgeCount> edges;
};

// SUMO edgedata XML (<meandata><interval begin end><edge id entered=.../>): the first interval;
// a count from `entered`. nullopt with a "traffic-counts" diagnostic naming the file and line
// when it is not such a file; edges without a usable count are skipped with a warning each.
std::optional<EdgeCounts> readEdgeCounts(const std::filesystem::path& file, Diagnostics& diagnostics);
// The same from the file's bytes; `where` names it in the diagnostics.
std::optional<EdgeCounts> parseEdgeCounts(std::string_view bytes, const std::string& where,
                                          Diagnostics& diagnostics);
std::string edgeCountsXml(const EdgeCounts& counts);

// GEH of a simulated against a counted hourly flow.
double geh(double simulated_per_h, double counted_per_h);

struct EdgeComparison {
  std::string edge;
  double counted = 0, simulated = 0;  // over the interval
  double geh = 0;                     // on hourly flows
  bool calibrated = true;             // false: held out of the calibration
};

struct Calibration {
  std::vector<EdgeComparison> edges;
  std::size_t vehicles = 0;  // routes routeSampler chose
  // Share of edges with GEH < 5, over the calibrated and the held-out ones.
  double calibrated_share = 0, held_out_share = 0;
};

struct CalibrationOptions {
  unsigned seed = 42;
  // Every hold_out_every-th counted edge (1-based: 3 holds out the 3rd, 6th, ...) is left out of
  // the calibration and only compared; 0: none.
  unsigned hold_out_every = 0;
  std::string vehicle_class = "passenger";
  // One candidate route departing every this many seconds: a city's network needs many more
  // candidates than a corridor's for every counted edge to lie on some of them.
  double candidate_period_s = 3;
  // When both are set: the interval simulated and compared instead of the counts file's (files
  // whose interval covers more than the counting period).
  std::optional<double> begin_s, end_s;
};

std::optional<Calibration> calibrateToCounts(const std::filesystem::path& net_file, const EdgeCounts& counts,
                                             const CalibrationOptions& options,
                                             const std::filesystem::path& work_dir, Diagnostics& diagnostics);

}  // namespace polis
