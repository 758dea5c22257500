#pragma once
// The SUMO road network of a scene, built by netconvert from the same OSM extract the city is
// built from (netconvert reads OSM XML: a PBF extract is converted with libosmium first) with
// the options SUMO documents for OSM imports, and cached under a hash of the converted input
// and the options: the second run of a scene reuses it.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "importers/diagnostics.hpp"
#include "importers/street_record.hpp"
#include "traffic/net_edges.hpp"

namespace polis {

// What netconvert is run with besides its input and output: SUMO's recommendations for OSM
// (geometry simplified, ramps guessed, junction clusters joined, signals guessed from OSM's
// traffic_signals nodes, simple ones discarded, joint signals joined), sidewalks and crossings
// guessed where OSM has none, and the urban German type maps.
std::vector<std::string> netconvertOptions(const std::filesystem::path& sumo_home);

struct SumoNetwork {
  std::filesystem::path net_file;  // <cache>/<hash>.net.xml
  std::string hash;                // of the converted input and the options, hex
  bool from_cache = false;
};

// nullopt: no network, with one "traffic-network" diagnostic naming the file and netconvert's
// last words (SUMO not installed, an extract netconvert cannot use).
// With `streets` (the city's street records from the same extract) the network's lanes are
// then laid out as the city renders them (importers/street_lanes.hpp): each edge's road lanes
// as wide as our lanes, both directions of a way about its centreline (streetLanePatch,
// applied by a second netconvert run and cached as well).
std::optional<SumoNetwork> buildSumoNetwork(const std::filesystem::path& osm,
                                            const std::filesystem::path& cache_dir,
                                            Diagnostics& diagnostics,
                                            const std::vector<StreetWay>* streets = nullptr);

// The edge patch (netconvert's plain edges XML) giving a network's road lanes our widths and
// placing both directions of a way about the way (spreadType roadCenter).
std::string streetLanePatch(const NetEdges& net, const std::vector<StreetWay>& streets);

// $POLIS_CACHE_DIR/sumo, else $XDG_CACHE_HOME/polis/sumo, else ~/.cache/polis/sumo.
std::filesystem::path defaultSumoCacheDir();

}  // namespace polis
