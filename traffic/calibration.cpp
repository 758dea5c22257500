#include "traffic/calibration.hpp"

#include <expat.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "support/atomic_file.hpp"
#include "traffic/sumo_arguments.hpp"
#include "traffic/sumo_tools.hpp"

namespace polis {
namespace fs = std::filesystem;
namespace {

struct CountsParse {
  EdgeCounts counts;
  int intervals = 0;
  bool meandata = false;
  bool bad_interval = false;
  // Simulated counts: vehicles inserted on an edge pass its counting point too, but SUMO counts
  // them as departed, not entered.
  bool add_departed = false;
  std::vector<std::string> problems;  // "line N: ..."
  XML_Parser parser = nullptr;
};

const char* attributeOf(const char** attributes, const char* name) {
  for (int i = 0; attributes[i]; i += 2)
    if (std::strcmp(attributes[i], name) == 0) return attributes[i + 1];
  return nullptr;
}

bool number(const char* text, double& out) {
  if (!text) return false;
  char* end = nullptr;
  out = std::strtod(text, &end);
  return end != text && *end == '\0' && std::isfinite(out);
}

void onStart(void* user, const char* name, const char** attributes) {
  auto& p = *static_cast<CountsParse*>(user);
  const std::string line = "line " + std::to_string(XML_GetCurrentLineNumber(p.parser));
  if (std::strcmp(name, "meandata") == 0) p.meandata = true;
  if (std::strcmp(name, "interval") == 0 && ++p.intervals == 1) {
    if (!number(attributeOf(attributes, "begin"), p.counts.begin_s) ||
        !number(attributeOf(attributes, "end"), p.counts.end_s) || p.counts.end_s <= p.counts.begin_s) {
      p.problems.push_back(line + ": <interval> needs numbers begin < end");
      p.bad_interval = true;
    }
  }
  if (std::strcmp(name, "edge") == 0 && p.intervals == 1) {
    const char* id = attributeOf(attributes, "id");
    double count = 0;
    if (!id || !*id || !number(attributeOf(attributes, "entered"), count) || count < 0) {
      p.problems.push_back(line + ": <edge> needs an id and a count entered >= 0; skipped");
      return;
    }
    double departed = 0;
    if (p.add_departed && number(attributeOf(attributes, "departed"), departed) && departed > 0) count += departed;
    p.counts.edges.push_back({id, count});
  }
}

std::string readAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string where(const fs::path& file) { return file.string(); }

}  // namespace

std::optional<EdgeCounts> readEdgeCounts(const fs::path& file, Diagnostics& diagnostics) {
  std::ifstream probe(file);
  if (!probe) {
    diagnostics.warn("traffic-counts", where(file), "cannot open the counts file");
    return std::nullopt;
  }
  return parseEdgeCounts(readAll(file), where(file), diagnostics);
}

namespace {

std::optional<EdgeCounts> parseCounts(std::string_view bytes, const std::string& file, Diagnostics& diagnostics,
                                      bool add_departed) {
  CountsParse p;
  p.add_departed = add_departed;
  p.parser = XML_ParserCreate(nullptr);
  XML_SetUserData(p.parser, &p);
  XML_SetStartElementHandler(p.parser, onStart);
  const bool ok = XML_Parse(p.parser, bytes.data(), int(bytes.size()), 1) != XML_STATUS_ERROR;
  const std::string parse_error = ok ? "" : std::string(XML_ErrorString(XML_GetErrorCode(p.parser))) + " at line " +
                                                std::to_string(XML_GetCurrentLineNumber(p.parser)) + ":" +
                                                std::to_string(XML_GetCurrentColumnNumber(p.parser));
  XML_ParserFree(p.parser);
  if (!ok || !p.meandata || p.intervals == 0) {
    diagnostics.warn("traffic-counts", file,
                     ok ? "not SUMO edgedata (<meandata><interval>)" : "not XML: " + parse_error);
    return std::nullopt;
  }
  for (const std::string& problem : p.problems) diagnostics.warn("traffic-counts", file + " " + problem, "");
  if (p.bad_interval) return std::nullopt;
  if (p.counts.edges.empty()) {
    diagnostics.warn("traffic-counts", file, "no edge with a count in the first interval");
    return std::nullopt;
  }
  return p.counts;
}

}  // namespace

std::optional<EdgeCounts> parseEdgeCounts(std::string_view bytes, const std::string& file,
                                          Diagnostics& diagnostics) {
  return parseCounts(bytes, file, diagnostics, false);
}

std::string edgeCountsXml(const EdgeCounts& counts) {
  std::string xml = "<meandata>\n  <interval begin=\"" + std::to_string(counts.begin_s) + "\" end=\"" +
                    std::to_string(counts.end_s) + "\" id=\"counts\">\n";
  for (const EdgeCount& e : counts.edges) {
    char line[256];
    std::snprintf(line, sizeof line, "    <edge id=\"%s\" entered=\"%.0f\"/>\n", e.edge.c_str(), e.count);
    xml += line;
  }
  return xml + "  </interval>\n</meandata>\n";
}

double geh(double simulated_per_h, double counted_per_h) {
  const double sum = simulated_per_h + counted_per_h;
  if (sum <= 0) return 0;
  const double d = simulated_per_h - counted_per_h;
  return std::sqrt(2.0 * d * d / sum);
}

std::optional<Calibration> calibrateToCounts(const fs::path& net_file, const EdgeCounts& given,
                                             const CalibrationOptions& options, const fs::path& work_dir,
                                             Diagnostics& diagnostics) {
  EdgeCounts counts = given;
  if (options.begin_s && options.end_s && *options.end_s > *options.begin_s)
    counts.begin_s = *options.begin_s, counts.end_s = *options.end_s;
  const auto home = sumoHome();
  if (!home) {
    diagnostics.warn("traffic-counts", net_file.string(), "SUMO is not installed: no calibration");
    return std::nullopt;
  }
  std::error_code ec;
  fs::create_directories(work_dir, ec);
  const fs::path tools = *home / "tools";
  auto fail = [&](const std::string& step, const ToolRun& run) {
    diagnostics.warn("traffic-counts", net_file.string(),
                     step + " failed (exit " + std::to_string(run.exit_code) + "): " + logTail(run.log));
    return std::nullopt;
  };
  // A network written by another SUMO version is rewritten by this one's netconvert first: SUMO
  // 1.15 asserts on bidirectional edges a later version wrote (Adlershof's).
  const fs::path net = work_dir / "network.net.xml";
  ToolRun rewrite = runTool({"netconvert", "-s", net_file.string(), "-o", net.string()}, work_dir / "netconvert.log");
  if (rewrite.exit_code != 0) return fail("netconvert", rewrite);
  // Candidate routes over the counting interval, each validated drivable (as the Adlershof
  // scenario's own commands do).
  const fs::path candidates = work_dir / "candidates.rou.xml";
  const std::string begin = std::to_string(counts.begin_s), end = std::to_string(counts.end_s);
  ToolRun run = runTool({sumoPython(), (tools / "randomTrips.py").string(), "-n", net.string(),
                         "-r", candidates.string(), "-o", (work_dir / "candidates.trips.xml").string(),
                         "--seed", std::to_string(options.seed), "--fringe-factor", "8", "-p", std::to_string(options.candidate_period_s), "-b", begin,
                         "-e", end, "--vehicle-class", options.vehicle_class, "--vclass", options.vehicle_class,
                         "--allow-fringe.min-length", "1000", "--lanes", "-L", "-l", "--validate",
                         "--min-distance", "300", "--remove-loops", "--trip-attributes", "departLane=\"best\""},
                        work_dir / "candidates.log");
  if (run.exit_code != 0) return fail("randomTrips.py", run);

  EdgeCounts used{counts.begin_s, counts.end_s, {}};
  Calibration result;
  for (std::size_t i = 0; i < counts.edges.size(); ++i) {
    const bool held_out = options.hold_out_every > 0 && (i + 1) % options.hold_out_every == 0;
    if (!held_out) used.edges.push_back(counts.edges[i]);
    result.edges.push_back({counts.edges[i].edge, counts.edges[i].count, 0, 0, !held_out});
  }
  const fs::path used_file = work_dir / "calibration_counts.xml";
  if (std::string error = writeFileAtomically(used_file, edgeCountsXml(used)); !error.empty()) {
    diagnostics.warn("traffic-counts", used_file.string(), error);
    return std::nullopt;
  }
  const fs::path sampled = work_dir / "sampled.rou.xml";
  run = runTool({sumoPython(), (tools / "routeSampler.py").string(), "-r", candidates.string(),
                 "--edgedata-files", used_file.string(), "-o", sampled.string(), "--seed",
                 std::to_string(options.seed), "--attributes", "departLane=\"best\""},
                work_dir / "sampler.log");
  if (run.exit_code != 0) return fail("routeSampler.py", run);
  for (std::size_t at = 0; (at = run.log.find("Wrote ", at)) != std::string::npos; ++at)
    result.vehicles = std::strtoul(run.log.c_str() + at + 6, nullptr, 10);

  // The simulation, with what entered each edge over the interval written out.
  const fs::path simulated = work_dir / "simulated_counts.xml";
  const fs::path additional = work_dir / "edgedata.add.xml";
  writeFileAtomically(additional, "<additional>\n  <edgeData id=\"simulated\" file=\"" + simulated.string() +
                                      "\" begin=\"" + begin + "\" end=\"" + end +
                                      "\" excludeEmpty=\"true\"/>\n</additional>\n");
  std::vector<std::string> sumo = sumoArguments(net, {sampled}, counts.begin_s, 1.0, options.seed);
  sumo.insert(sumo.end(), {"-a", additional.string(), "--end", end});
  run = runTool(sumo, work_dir / "sumo.log");
  if (run.exit_code != 0) return fail("sumo", run);
  Diagnostics quiet;
  const auto measured = parseCounts(readAll(simulated), simulated.string(), quiet, true);
  std::map<std::string, double> by_edge;
  if (measured)
    for (const EdgeCount& e : measured->edges) by_edge[e.edge] = e.count;
  const double per_hour = 3600.0 / (counts.end_s - counts.begin_s);
  std::size_t calibrated = 0, calibrated_good = 0, held = 0, held_good = 0;
  for (EdgeComparison& e : result.edges) {
    e.simulated = by_edge.count(e.edge) ? by_edge[e.edge] : 0;
    e.geh = geh(e.simulated * per_hour, e.counted * per_hour);
    const bool good = e.geh < 5;
    if (e.calibrated) calibrated += 1, calibrated_good += good;
    else held += 1, held_good += good;
  }
  result.calibrated_share = calibrated ? double(calibrated_good) / double(calibrated) : 0;
  result.held_out_share = held ? double(held_good) / double(held) : 0;
  return result;
}

}  // namespace polis
