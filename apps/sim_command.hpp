#pragma once
// `polis sim`: the traffic simulation's own tools.
//   prepare    the scene's SUMO network and demand for an hour, cached for the renders
//   stats      a simulated stretch of the scene's day: vehicles, speeds, how well they lie on
//              the rendered lanes, where netconvert's network disagrees with our streets
//   calibrate  a SUMO network's demand (given, or the scene's) calibrated to traffic counts
//              (traffic/calibration.hpp; by edge, or by OSM way: traffic/way_counts.hpp), GEH
//              per counted edge, those held out of the calibration included
#include <optional>
#include <string>

#include "scene/source.hpp"

namespace CLI {
class App;
}

namespace polis {

struct SimCommand {
  CLI::App* calibrate = nullptr;
  CLI::App* prepare = nullptr;
  CLI::App* stats = nullptr;
  // calibrate
  std::string net, counts, work_dir = "out/calibration";
  unsigned hold_out_every = 0;
  std::optional<double> begin_s, end_s;
  std::optional<int> count_hour;
  // prepare, stats
  SourceArgs source;
  double hour = 8.0;           // local time the stretch starts at
  double duration_s = 3600;    // how long it lasts (after the warm-up)
  double sample_s = 10;        // stats: vehicles read every
  std::optional<double> density;  // cars per hour per km of lane, the day's mean (else the scene's)
  std::string json;            // stats: also written here
  std::optional<unsigned> seed;    // else the scene's, else 42
  bool parsed() const;
  int run() const;  // calibrate: 0 every edge GEH < 5, 1 some not; 2: unusable input
};

// `add_source` adds the scene options (--scene, --osm, ...) the way every command has them.
void addSimCommand(CLI::App& app, SimCommand& cmd, void (*add_source)(CLI::App&, SourceArgs&));

}  // namespace polis
