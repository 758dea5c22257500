#include "traffic/sumo_network.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <algorithm>

#include <glm/geometric.hpp>

#include <osmium/io/any_input.hpp>
#include <osmium/io/xml_output.hpp>
#include <osmium/io/output_iterator.hpp>
#include <osmium/io/reader.hpp>
#include <osmium/io/writer.hpp>

#include "importers/street_lanes.hpp"
#include "support/atomic_file.hpp"
#include "support/fnv1a.hpp"
#include "traffic/sumo_tools.hpp"

namespace polis {
namespace fs = std::filesystem;
namespace {

std::string hex(uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

std::string readAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The extract as OSM XML (what netconvert reads), written to `xml`.
std::string convertToXml(const fs::path& osm, const fs::path& xml) {
  try {
    osmium::io::Reader reader(osm.string());
    osmium::io::Header header = reader.header();
    osmium::io::Writer writer(xml.string(), header, osmium::io::overwrite::allow);
    while (osmium::memory::Buffer buffer = reader.read()) writer(std::move(buffer));
    writer.close();
    reader.close();
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

// Runs netconvert into `net_file` (a temporary name first, renamed once it succeeded).
std::string runNetconvert(std::vector<std::string> argv, const fs::path& net_file, const fs::path& log) {
  const fs::path temporary = temporaryPathFor(net_file);
  argv.insert(argv.begin() + 1, {"--output-file", temporary.string()});
  const ToolRun run = runTool(argv, log);
  if (run.exit_code != 0 || !fs::exists(temporary)) {
    discardFile(temporary);
    return "netconvert failed (exit " + std::to_string(run.exit_code) + "): " + logTail(run.log);
  }
  return commitFile(temporary, net_file);
}

// `line` shifted `lateral` metres to the left (mitred, the mitre capped at twice the shift).
std::vector<glm::dvec2> offsetLeft(const std::vector<glm::dvec2>& line, double lateral) {
  std::vector<glm::dvec2> out;
  const std::size_t n = line.size();
  for (std::size_t i = 0; i < n; ++i) {
    auto leftOf = [&](std::size_t a, std::size_t b) {
      const glm::dvec2 d = line[b] - line[a];
      const double len = glm::length(d);
      return len > 1e-9 ? glm::dvec2(-d.y, d.x) / len : glm::dvec2(0);
    };
    const glm::dvec2 before = i > 0 ? leftOf(i - 1, i) : leftOf(0, 1);
    const glm::dvec2 after = i + 1 < n ? leftOf(i, i + 1) : before;
    glm::dvec2 normal = before + after;
    const double len = glm::length(normal);
    normal = len > 1e-9 ? normal / len : before;
    const double cos_half = glm::dot(normal, before);
    out.push_back(line[i] + normal * (lateral / std::max(cos_half, 0.5)));
  }
  return out;
}

// For a one-way edge spread to the right of the way (netconvert does so where a contraflow
// edge, for bicycles, runs beside it): the shape that puts its road lanes (`road_width`
// together, the edge's leftmost lanes) about the way's centreline instead. A centred one-way
// edge needs none: netconvert moved its shape aside by half the sidewalk it added, so the
// road lanes stay about the way.
std::optional<std::string> onewayShape(const NetEdge& edge, double road_width) {
  const NetLane& leftmost = edge.lanes.back();
  if (edge.spread != "right" || !leftmost.road || leftmost.shape.size() < 2) return std::nullopt;
  const double axis = 0.5 * leftmost.width_m;  // the way, at the leftmost lane's left border
  const std::vector<glm::dvec2> shape = offsetLeft(leftmost.shape, axis + 0.5 * road_width);
  std::string text;
  char point[64];
  for (std::size_t i = 0; i < shape.size(); ++i) {
    const char* gap = text.empty() ? "" : " ";
    if (leftmost.shape_z.empty()) {
      std::snprintf(point, sizeof point, "%s%.2f,%.2f", gap, shape[i].x, shape[i].y);
    } else {
      std::snprintf(point, sizeof point, "%s%.2f,%.2f,%.2f", gap, shape[i].x, shape[i].y, leftmost.shape_z[i]);
    }
    text += point;
  }
  return text;
}

// What streetLanePatch reads of the streets, and the version of its rules (raise it when they
// change, so that no network laid out by the old ones is reused).
std::string laneLayoutKey(const std::vector<StreetWay>& streets) {
  std::string key = "lanes-1\n";
  char line[128];
  for (const StreetWay& w : streets) {
    std::snprintf(line, sizeof line, "%lld %d %d %d %d %d %.3f\n", static_cast<long long>(w.osm_id),
                  int(w.road_class), int(w.oneway), w.lanes, w.lanes_forward, w.lanes_backward, w.width_m);
    key += line;
  }
  return key;
}

}  // namespace

std::string streetLanePatch(const NetEdges& net, const std::vector<StreetWay>& streets) {
  std::unordered_map<int64_t, const StreetWay*> by_id;
  for (const StreetWay& way : streets) by_id.emplace(way.osm_id, &way);
  // Edges in id order: the patch, and so the cache key, does not depend on hashing order.
  std::vector<const NetEdge*> edges;
  for (const auto& [id, edge] : net.edges) edges.push_back(&edge);
  std::sort(edges.begin(), edges.end(), [](const NetEdge* a, const NetEdge* b) { return a->id < b->id; });
  std::string patch = "<edges>\n";
  char line[160];
  for (const NetEdge* edge : edges) {
    if (edge->osm_ways.empty() || edge->roadLanes() == 0) continue;
    const auto way = by_id.find(edge->osm_ways.front());
    if (way == by_id.end() || !isVehicleRoad(way->second->road_class)) continue;
    const LaneLayout l = layoutOf(*way->second);
    // A shared lane: each direction keeps to its half of the carriageway.
    const double width = std::max(1.0, l.shared ? 0.5 * way->second->width_m : l.lane);
    const std::optional<std::string> shape =
        way->second->oneway == Oneway::No ? std::nullopt : onewayShape(*edge, width * edge->roadLanes());
    if (shape) {
      patch += "  <edge id=\"" + edge->id + "\" spreadType=\"right\" shape=\"" + *shape + "\">";
    } else {
      patch += "  <edge id=\"" + edge->id + "\" spreadType=\"" +
               (way->second->oneway == Oneway::No ? "roadCenter" : edge->spread) + "\">";
    }
    for (std::size_t i = 0; i < edge->lanes.size(); ++i) {
      if (!edge->lanes[i].road) continue;
      std::snprintf(line, sizeof line, "<lane index=\"%zu\" width=\"%.2f\"/>", i, width);
      patch += line;
    }
    patch += "</edge>\n";
  }
  return patch + "</edges>\n";
}

std::vector<std::string> netconvertOptions(const fs::path& sumo_home) {
  const fs::path maps = sumo_home / "data" / "typemap";
  return {"--type-files",
          (maps / "osmNetconvert.typ.xml").string() + "," + (maps / "osmNetconvertUrbanDe.typ.xml").string() +
              "," + (maps / "osmNetconvertPedestrians.typ.xml").string(),
          "--geometry.remove", "--ramps.guess", "--junctions.join", "--tls.guess-signals",
          "--tls.discard-simple", "--tls.join", "--sidewalks.guess",
          "--osm.elevation", "--output.street-names", "--output.original-names",
          "--no-turnarounds.except-deadend"};
}

fs::path defaultSumoCacheDir() {
  if (const char* dir = std::getenv("POLIS_CACHE_DIR"); dir && *dir) return fs::path(dir) / "sumo";
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return fs::path(xdg) / "polis" / "sumo";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "polis" / "sumo";
  return fs::temp_directory_path() / "polis-sumo";
}

namespace {

// The network as netconvert builds it from the extract, cached under the input's hash.
std::optional<SumoNetwork> buildRawNetwork(const fs::path& osm, const fs::path& cache_dir, Diagnostics& diagnostics) {
  const std::optional<fs::path> home = sumoHome();
  if (!home) {
    diagnostics.warn("traffic-network", osm.string(),
                     "SUMO is not installed (Debian packages sumo and sumo-tools, or SUMO_HOME): no traffic");
    return std::nullopt;
  }
  std::error_code ec;
  fs::create_directories(cache_dir, ec);
  if (ec) {
    diagnostics.warn("traffic-network", cache_dir.string(), "cannot create the cache folder: " + ec.message());
    return std::nullopt;
  }
  const fs::path xml = temporaryPathFor(cache_dir / "input.osm");
  if (std::string error = convertToXml(osm, xml); !error.empty()) {
    discardFile(xml);
    diagnostics.warn("traffic-network", osm.string(), "cannot read the extract for netconvert: " + error);
    return std::nullopt;
  }
  const std::vector<std::string> options = netconvertOptions(*home);
  uint64_t hash = fnv1a(readAll(xml));
  for (const std::string& o : options) hash = fnv1a(o + '\n', hash);
  SumoNetwork network;
  network.hash = hex(hash);
  network.net_file = cache_dir / (network.hash + ".net.xml");
  if (fs::exists(network.net_file)) {
    discardFile(xml);
    network.from_cache = true;
    return network;
  }
  std::vector<std::string> argv{"netconvert", "--osm-files", xml.string()};
  argv.insert(argv.end(), options.begin(), options.end());
  const std::string error = runNetconvert(argv, network.net_file, cache_dir / (network.hash + ".netconvert.log"));
  discardFile(xml);
  if (!error.empty()) {
    diagnostics.warn("traffic-network", osm.string(), error + "; no traffic");
    return std::nullopt;
  }
  return network;
}

}  // namespace

std::optional<SumoNetwork> buildSumoNetwork(const fs::path& osm, const fs::path& cache_dir,
                                            Diagnostics& diagnostics, const std::vector<StreetWay>* streets) {
  auto network = buildRawNetwork(osm, cache_dir, diagnostics);
  if (!network || !streets) return network;
  // The patch follows from the raw network and the streets' lane fields: keyed by those, a
  // cached network is found without reading the raw one (a city's is tens of megabytes).
  SumoNetwork laid;
  laid.hash = hex(fnv1a(laneLayoutKey(*streets), fnv1a(network->hash)));
  laid.net_file = cache_dir / (laid.hash + ".net.xml");
  if (fs::exists(laid.net_file)) {
    laid.from_cache = true;
    return laid;
  }
  std::string error;
  const auto edges = readNetEdges(network->net_file, error);
  if (!edges) {
    diagnostics.warn("traffic-network", network->net_file.string(), error + "; no traffic");
    return std::nullopt;
  }
  const std::string patch = streetLanePatch(*edges, *streets);
  const fs::path patch_file = cache_dir / (laid.hash + ".lanes.edg.xml");
  if (error = writeFileAtomically(patch_file, patch); !error.empty()) {
    diagnostics.warn("traffic-network", patch_file.string(), error + "; no traffic");
    return std::nullopt;
  }
  error = runNetconvert({"netconvert", "--sumo-net-file", network->net_file.string(), "--edge-files",
                         patch_file.string(), "--output.street-names", "--output.original-names"},
                        laid.net_file, cache_dir / (laid.hash + ".netconvert.log"));
  if (!error.empty()) {
    diagnostics.warn("traffic-network", network->net_file.string(), "laying out the lanes: " + error + "; no traffic");
    return std::nullopt;
  }
  return laid;
}

}  // namespace polis
