#include "traffic/sumo_network.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <osmium/io/any_input.hpp>
#include <osmium/io/xml_output.hpp>
#include <osmium/io/output_iterator.hpp>
#include <osmium/io/reader.hpp>
#include <osmium/io/writer.hpp>

#include "support/atomic_file.hpp"
#include "traffic/sumo_tools.hpp"

namespace polis {
namespace fs = std::filesystem;
namespace {

// FNV-1a: a cache key, not a defence against forgery.
uint64_t fnv1a(std::string_view bytes, uint64_t hash = 14695981039346656037ull) {
  for (unsigned char c : bytes) hash = (hash ^ c) * 1099511628211ull;
  return hash;
}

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

}  // namespace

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

std::optional<SumoNetwork> buildSumoNetwork(const fs::path& osm, const fs::path& cache_dir,
                                            Diagnostics& diagnostics) {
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
  // netconvert writes its own file: to a temporary name, renamed once it succeeded.
  const fs::path temporary = temporaryPathFor(network.net_file);
  std::vector<std::string> argv{"netconvert", "--osm-files", xml.string(), "--output-file", temporary.string()};
  argv.insert(argv.end(), options.begin(), options.end());
  const ToolRun run = runTool(argv, cache_dir / (network.hash + ".netconvert.log"));
  discardFile(xml);
  if (run.exit_code != 0 || !fs::exists(temporary)) {
    discardFile(temporary);
    diagnostics.warn("traffic-network", osm.string(),
                     "netconvert failed (exit " + std::to_string(run.exit_code) + "): " + logTail(run.log) +
                         "; no traffic");
    return std::nullopt;
  }
  if (std::string error = commitFile(temporary, network.net_file); !error.empty()) {
    diagnostics.warn("traffic-network", network.net_file.string(), error + "; no traffic");
    return std::nullopt;
  }
  return network;
}

}  // namespace polis
