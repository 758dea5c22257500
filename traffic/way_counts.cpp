#include "traffic/way_counts.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

namespace polis {
namespace fs = std::filesystem;
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::optional<CountDirection> directionOf(std::string_view text) {
  if (text == "forward") return CountDirection::Forward;
  if (text == "backward") return CountDirection::Backward;
  if (text == "both") return CountDirection::Both;
  return std::nullopt;
}

// One record's fields checked; the reason it is unusable, or empty.
std::string check(const WayCount& c) {
  if (c.way <= 0) return "way id must be a positive OSM id";
  if (c.hour < 0 || c.hour > 23) return "hour must be 0-23";
  if (!std::isfinite(c.count) || c.count < 0 || c.count > 1e6) return "count must be 0-1000000 vehicles";
  return {};
}

template <typename T>
bool parseNumber(std::string_view text, T& value) {
  text = trim(text);
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

double laneLength(const NetEdge& edge) {
  if (edge.lanes.empty()) return 0;
  const auto& shape = edge.lanes.front().shape;
  double length = 0;
  for (std::size_t i = 1; i < shape.size(); ++i) length += glm::length(shape[i] - shape[i - 1]);
  return length;
}

}  // namespace

std::optional<std::vector<WayCount>> parseWayCountsCsv(std::string_view text, const std::string& where,
                                                       Diagnostics& diagnostics) {
  std::vector<WayCount> counts;
  bool header = false;
  int line_number = 0;
  while (!text.empty()) {
    const std::size_t end = std::min(text.find('\n'), text.size());
    const std::string_view line = trim(text.substr(0, end));
    text.remove_prefix(std::min(end + 1, text.size()));
    ++line_number;
    const std::string at = where + ":" + std::to_string(line_number);
    if (line.empty() || line.front() == '#') continue;
    std::vector<std::string_view> fields;
    for (std::string_view rest = line;;) {
      const std::size_t comma = rest.find(',');
      fields.push_back(trim(rest.substr(0, comma)));
      if (comma == std::string_view::npos) break;
      rest.remove_prefix(comma + 1);
    }
    if (!header) {
      if (fields.size() != 4 || fields[0] != "way" || fields[1] != "direction" || fields[2] != "hour" ||
          fields[3] != "count") {
        diagnostics.warn("traffic-counts", at, "the first line must be the header way,direction,hour,count");
        return std::nullopt;
      }
      header = true;
      continue;
    }
    if (fields.size() != 4) {
      diagnostics.warn("traffic-counts", at, "expected 4 fields (way,direction,hour,count), found " +
                                                 std::to_string(fields.size()) + "; row skipped");
      continue;
    }
    WayCount c;
    c.where = at;
    const auto direction = directionOf(fields[1]);
    if (!parseNumber(fields[0], c.way) || !direction || !parseNumber(fields[2], c.hour) ||
        !parseNumber(fields[3], c.count)) {
      diagnostics.warn("traffic-counts", at,
                       "not a count: \"" + std::string(line) +
                           "\" (way id, forward|backward|both, hour 0-23, vehicles); row skipped");
      continue;
    }
    c.direction = *direction;
    if (std::string problem = check(c); !problem.empty()) {
      diagnostics.warn("traffic-counts", at, problem + "; row skipped");
      continue;
    }
    counts.push_back(c);
  }
  if (!header) {
    diagnostics.warn("traffic-counts", where, "empty: no header way,direction,hour,count");
    return std::nullopt;
  }
  if (counts.empty()) {
    diagnostics.warn("traffic-counts", where, "no usable count");
    return std::nullopt;
  }
  return counts;
}

std::optional<std::vector<WayCount>> readWayCountsCsv(const fs::path& file, Diagnostics& diagnostics) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    diagnostics.warn("traffic-counts", file.string(), "cannot open the counts file");
    return std::nullopt;
  }
  std::stringstream text;
  text << in.rdbuf();
  return parseWayCountsCsv(text.str(), file.string(), diagnostics);
}

std::optional<std::vector<WayCount>> parseWayCountsJson(std::string_view text, const std::string& where,
                                                        Diagnostics& diagnostics) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // syntax, and numbers beyond a double (406)
    diagnostics.warn("traffic-counts", where, std::string("not JSON: ") + e.what());
    return std::nullopt;
  }
  if (!root.is_object() || !root.contains("counts") || !root["counts"].is_array()) {
    diagnostics.warn("traffic-counts", where, "expected {\"counts\": [...]}");
    return std::nullopt;
  }
  std::vector<WayCount> counts;
  const auto& records = root["counts"];
  for (std::size_t i = 0; i < records.size(); ++i) {
    const auto& r = records[i];
    const std::string at = where + " counts[" + std::to_string(i) + "]";
    WayCount c;
    c.where = at;
    std::optional<CountDirection> direction;
    if (r.is_object() && r.contains("direction") && r["direction"].is_string())
      direction = directionOf(r["direction"].get<std::string>());
    if (!r.is_object() || !r.contains("way") || !r["way"].is_number_integer() || !direction ||
        !r.contains("hour") || !r["hour"].is_number_integer() || !r.contains("count") || !r["count"].is_number()) {
      diagnostics.warn("traffic-counts", at,
                       "expected {\"way\": id, \"direction\": forward|backward|both, \"hour\": 0-23, "
                       "\"count\": vehicles}; skipped");
      continue;
    }
    c.way = r["way"].get<int64_t>();
    c.direction = *direction;
    c.hour = int(std::clamp<int64_t>(r["hour"].get<int64_t>(), -1, 24));
    c.count = r["count"].get<double>();
    if (std::string problem = check(c); !problem.empty()) {
      diagnostics.warn("traffic-counts", at, problem + "; skipped");
      continue;
    }
    counts.push_back(c);
  }
  if (counts.empty()) {
    diagnostics.warn("traffic-counts", where, "no usable count");
    return std::nullopt;
  }
  return counts;
}

std::optional<EdgeCounts> edgeCountsForHour(const std::vector<WayCount>& counts, int hour, const NetEdges& net,
                                            Diagnostics& diagnostics) {
  // The longest edge of each way and direction (false: along the way).
  std::map<std::pair<int64_t, bool>, std::pair<double, const NetEdge*>> longest;
  for (const auto& [id, edge] : net.edges) {
    if (edge.roadLanes() == 0) continue;
    const double length = laneLength(edge);
    for (int64_t way : edge.osm_ways) {
      auto& best = longest[{way, edge.against_way}];
      if (!best.second || length > best.first || (length == best.first && edge.id < best.second->id))
        best = {length, &edge};
    }
  }
  std::map<std::string, double> by_edge;
  for (const WayCount& c : counts) {
    if (c.hour != hour) continue;
    const auto along = longest.find({c.way, false}), against = longest.find({c.way, true});
    const NetEdge* forward = along == longest.end() ? nullptr : along->second.second;
    const NetEdge* backward = against == longest.end() ? nullptr : against->second.second;
    if (!forward && !backward) {
      diagnostics.warn("traffic-counts", c.where, "way " + std::to_string(c.way) + " has no road in the network; skipped");
      continue;
    }
    if (c.direction == CountDirection::Forward || c.direction == CountDirection::Backward) {
      const NetEdge* edge = c.direction == CountDirection::Forward ? forward : backward;
      if (!edge) {
        diagnostics.warn("traffic-counts", c.where,
                         "way " + std::to_string(c.way) + " has no " +
                             (c.direction == CountDirection::Forward ? "forward" : "backward") +
                             " direction in the network (one way?); skipped");
        continue;
      }
      by_edge[edge->id] += c.count;
    } else if (forward && backward) {
      by_edge[forward->id] += 0.5 * c.count;
      by_edge[backward->id] += 0.5 * c.count;
    } else {
      by_edge[(forward ? forward : backward)->id] += c.count;
    }
  }
  if (by_edge.empty()) {
    diagnostics.warn("traffic-counts", counts.empty() ? std::string() : counts.front().where,
                     "no count for hour " + std::to_string(hour) + " on a way of the network");
    return std::nullopt;
  }
  EdgeCounts out;
  out.begin_s = hour * 3600.0;
  out.end_s = out.begin_s + 3600.0;
  for (const auto& [edge, count] : by_edge) out.edges.push_back({edge, count});
  return out;
}

}  // namespace polis
