#pragma once
// Traffic counts keyed by OSM way, as a city's counting stations publish them: per way, travel
// direction and hour of the day, the vehicles counted. Read from CSV or from a live JSON
// answer, and placed on a SUMO network built from OSM (edges know their ways) as the edge
// counts the calibration takes (traffic/calibration.hpp).
//
// CSV: a header `way,direction,hour,count`, then one row each; `#` starts a comment line.
//   direction  forward (the way's node order), backward, or both (a cross-section count: split
//              evenly between the directions, all of it on a one-way street's)
//   hour       0-23, the hour starting then (local time)
// JSON: {"counts": [{"way": 123, "direction": "forward", "hour": 8, "count": 640}, ...]}
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "importers/diagnostics.hpp"
#include "traffic/calibration.hpp"
#include "traffic/net_edges.hpp"

namespace polis {

enum class CountDirection : uint8_t { Forward, Backward, Both };

struct WayCount {
  int64_t way = 0;
  CountDirection direction = CountDirection::Both;
  int hour = 0;
  double count = 0;
  std::string where;  // file:line, or the URL and the record's index
};

// Rows that cannot be read are skipped with a "traffic-counts" warning naming file:line and
// what was wrong; nullopt (with a warning) when nothing usable is left or the file is unreadable.
std::optional<std::vector<WayCount>> parseWayCountsCsv(std::string_view text, const std::string& where,
                                                       Diagnostics& diagnostics);
std::optional<std::vector<WayCount>> readWayCountsCsv(const std::filesystem::path& file, Diagnostics& diagnostics);
std::optional<std::vector<WayCount>> parseWayCountsJson(std::string_view text, const std::string& where,
                                                        Diagnostics& diagnostics);

// The counts of `hour` on the network's edges: each way's count on the longest edge made from
// it in that direction (a counting station counts at one place). Ways the network lacks are
// skipped with a warning each; nullopt when none of that hour is left.
std::optional<EdgeCounts> edgeCountsForHour(const std::vector<WayCount>& counts, int hour, const NetEdges& net,
                                            Diagnostics& diagnostics);

}  // namespace polis
